# The `imutk` Python package: the pybind11 extension imutk._core over the library, and the pure-Python modules
# beside it (AllanTools-shaped deviations, result records, Dask fleet analysis). Both land in
# ${PROJECT_BINARY_DIR}/python/imutk, so PYTHONPATH=build/python imports the build tree; `cmake --install` copies
# the package to IMUTK_PYTHON_INSTALL_DIR.

# Debian's interpreter by default: Debian's numpy, pytest and dask serve /usr/bin/python3, and a pyenv or other
# python3 earlier on PATH would otherwise be picked (-DPython3_EXECUTABLE=... chooses another one).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(package_dir ${PROJECT_BINARY_DIR}/python/imutk)
pybind11_add_module(imutk_python MODULE
  src/module.cpp
  src/errors.cpp
  src/json_value.cpp
  src/read_options.cpp
  src/deviation_binding.cpp
  src/log_binding.cpp
  src/analysis_binding.cpp
  src/placement_binding.cpp
  src/kalman_binding.cpp
  src/balance_binding.cpp)
target_link_libraries(imutk_python PRIVATE imutk::imutk imutk_warnings)
target_compile_definitions(imutk_python PRIVATE IMUTK_VERSION="${PROJECT_VERSION}"
                                                IMUTK_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
set_target_properties(imutk_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${package_dir})

set(python_sources __init__.py errors.py records.py deviations.py fleet.py)
foreach(source ${python_sources})
  configure_file(imutk/${source} ${package_dir}/${source} COPYONLY)
endforeach()
# The interpreter the module was built for, which scripts/test.sh runs pytest with.
file(WRITE ${PROJECT_BINARY_DIR}/python/interpreter.txt "${Python3_EXECUTABLE}\n")

set(IMUTK_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "where `cmake --install` puts the imutk package (relative: under CMAKE_INSTALL_PREFIX)")
install(TARGETS imutk_python LIBRARY DESTINATION ${IMUTK_PYTHON_INSTALL_DIR}/imutk COMPONENT python)
list(TRANSFORM python_sources PREPEND imutk/)
install(FILES ${python_sources} DESTINATION ${IMUTK_PYTHON_INSTALL_DIR}/imutk COMPONENT python)
