add_library(imutk_test_support STATIC support/shared_data.cpp support/svg_legend.cpp)
target_include_directories(imutk_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(imutk_test_support PUBLIC GTest::gtest PRIVATE imutk_warnings)

# One folder per library module (and one for the commands); each joins once it has its CMakeLists.txt.
foreach(module core io allan synth figure noise stats kalman sim report apps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
add_subdirectory(fuzz)

# Issue 14's structural rules (thin commands, one thread starter, io alone opens logs, reasons on long functions).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME structure COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check_structure.py ${PROJECT_SOURCE_DIR})
