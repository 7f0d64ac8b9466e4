cmake_minimum_required(VERSION 3.25)
project(imutk VERSION 0.1.0 DESCRIPTION "IMU noise analysis and sensor placement for balancing robots" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(IMUTK_WERROR "Treat compiler warnings as errors (CI sets this)" OFF)
option(IMUTK_BUILD_TESTS "Build the GoogleTest suite" ON)
option(IMUTK_BUILD_BENCHMARKS "Build the Google Benchmark kernels" ON)
option(IMUTK_PYTHON "Build the imutk Python extension module (pybind11; python/)" ON)
option(IMUTK_FUZZ "Also build the libFuzzer targets in test/fuzz (clang; compile everything with -fsanitize=fuzzer-no-link)" OFF)

include(cmake/Dependencies.cmake)
include(cmake/ImutkModule.cmake)

if(IMUTK_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
endif()

# Library modules, in dependency order; each folder declares its own target (imutk_<name>).
foreach(module core io allan synth figure noise stats kalman sim report)
  if(EXISTS ${PROJECT_SOURCE_DIR}/src/${module}/CMakeLists.txt)
    add_subdirectory(src/${module})
  endif()
endforeach()

# The umbrella target every command links.
add_library(imutk INTERFACE)
add_library(imutk::imutk ALIAS imutk)
get_property(imutk_modules GLOBAL PROPERTY IMUTK_MODULES)
target_link_libraries(imutk INTERFACE ${imutk_modules})

add_subdirectory(apps)
if(IMUTK_PYTHON)
  add_subdirectory(python)
endif()
if(IMUTK_BUILD_TESTS)
  add_subdirectory(test)
endif()
if(IMUTK_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
