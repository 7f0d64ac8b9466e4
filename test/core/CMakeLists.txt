imutk_add_test(core_test SOURCES error_test.cpp atomic_file_test.cpp json_input_test.cpp parallel_test.cpp number_format_test.cpp unit_test.cpp DEPENDS imutk::core)
