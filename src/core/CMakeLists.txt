imutk_add_module(core SOURCES error.cpp atomic_file.cpp json_input.cpp vocabulary.cpp unit.cpp parallel.cpp number_format.cpp
                 DEPENDS nlohmann_json::nlohmann_json
                 PRIVATE_DEPENDS Threads::Threads)
