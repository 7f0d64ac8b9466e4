imutk_add_module(io
  SOURCES column_names.cpp column_choice.cpp time_column.cpp text_rows.cpp matio_diagnostics.cpp text_source.cpp timing.cpp finish.cpp text_tokens.cpp text_reader.cpp mat_header.cpp mat_reader.cpp
          ros2_imu.cpp imu_collector.cpp crc32.cpp mcap_reader.cpp ros2_sqlite_reader.cpp sqlite_read_ahead.cpp ulog_reader.cpp
          compressed_text.cpp contained_path.cpp input_stream.cpp spool.cpp ros1_bag_check.cpp ros1_bag_reader.cpp reader.cpp log_formats.cpp writer.cpp option_text.cpp
          mat_contents.cpp read_options_json.cpp
  DEPENDS imutk::core
  PRIVATE_DEPENDS imutk_fast_float PkgConfig::MATIO Threads::Threads PkgConfig::SQLITE3 PkgConfig::ZSTD
                  PkgConfig::LZ4 PkgConfig::ZLIB PkgConfig::LIBDEFLATE BZip2::BZip2 yaml-cpp imutk_ros1)
# The generated ROS 1 message headers use std::allocator<void>::rebind, removed in C++20.
set_source_files_properties(ros1_bag_reader.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
