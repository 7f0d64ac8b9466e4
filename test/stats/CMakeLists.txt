imutk_add_test(stats_test SOURCES stats_test.cpp manifest_test.cpp analysis_test.cpp thesis_test.cpp
               placement_results_file_test.cpp
               DEPENDS imutk::stats PkgConfig::MATIO)
target_include_directories(stats_test PRIVATE ${PROJECT_SOURCE_DIR}/src/stats)
