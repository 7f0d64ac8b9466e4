imutk_add_test(io_test
  SOURCES column_memory_test.cpp column_names_test.cpp parse_number_test.cpp option_text_test.cpp text_source_test.cpp timing_test.cpp time_column_test.cpp finish_test.cpp text_reader_test.cpp
          compressed_text_test.cpp input_stream_test.cpp spool_test.cpp mat_reader_test.cpp reader_test.cpp log_formats_test.cpp writer_test.cpp ros1_bag_check_test.cpp
          read_options_json_test.cpp ros2_imu_test.cpp crc32_test.cpp
  DEPENDS imutk::io PkgConfig::MATIO PkgConfig::ZLIB PkgConfig::ZSTD PkgConfig::LIBDEFLATE BZip2::BZip2 ${ROS_roslz4_LIBRARY})
target_include_directories(io_test PRIVATE ${PROJECT_SOURCE_DIR}/src/io)

# Recorded-message logs (ROS bags, MCAP, ULog, compressed CSV), written by the real writers before the tests run.
set(IMUTK_RECORDED_DIR ${PROJECT_BINARY_DIR}/test-data/recorded)
add_test(NAME io_recorded_logs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/recorded/make_logs.sh ${IMUTK_RECORDED_DIR}
                 ${PROJECT_BINARY_DIR}/test-data-tools ${PROJECT_SOURCE_DIR}/../shared/real/epfl_gyro_100hz.csv)
set_tests_properties(io_recorded_logs PROPERTIES FIXTURES_SETUP recorded_logs TIMEOUT 600)
add_executable(io_recorded_test recorded_reader_test.cpp)
target_link_libraries(io_recorded_test PRIVATE imutk::io imutk::allan imutk_test_support GTest::gtest_main
                                               imutk_warnings)
gtest_discover_tests(io_recorded_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "IMUTK_BUILD_DIR=${PROJECT_BINARY_DIR}" FIXTURES_REQUIRED recorded_logs)
