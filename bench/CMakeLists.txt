# Google Benchmark kernels; figures go into the README. Not run by ctest.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE imutk::imutk benchmark::benchmark_main imutk_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endforeach()
# The recorded-log benchmark writes its own MCAP and sqlite3 files.
target_link_libraries(recorded_bench PRIVATE PkgConfig::SQLITE3 PkgConfig::ZSTD PkgConfig::ZLIB)
target_include_directories(recorded_bench PRIVATE ${PROJECT_SOURCE_DIR}/src/io)  # the reader's sqlite3 VFS
# The GMWM bench shares the generated composite logs of the tests.
target_include_directories(gmwm_bench PRIVATE ${PROJECT_SOURCE_DIR}/test/support)
# The io bench times the text reader's row parser alone (src/io/text_rows.hpp).
target_include_directories(io_bench PRIVATE ${PROJECT_SOURCE_DIR}/src/io)
