add_library(imutk_cli STATIC common/cli.cpp common/recording_options.cpp)
target_include_directories(imutk_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(imutk_cli PUBLIC imutk::core imutk::io CLI11::CLI11 PRIVATE imutk_warnings)
target_compile_definitions(imutk_cli PRIVATE IMUTK_VERSION="${PROJECT_VERSION}")

# One folder per command; a folder joins the build once it has its CMakeLists.txt.
foreach(command allan-variance imu-synth placement-compare qr-tune balance-sim)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${command}/CMakeLists.txt)
    add_subdirectory(${command})
  endif()
endforeach()
