#pragma once
// The parts of the imutk._core extension, one per library area; module.cpp calls each register_* once.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>  // every part converts vectors and optionals: the casters are seen by all or none

namespace imutk::python {

void register_errors(pybind11::module_& module);
void register_deviations(pybind11::module_& module);
void register_log(pybind11::module_& module);
void register_analysis(pybind11::module_& module);
void register_placement(pybind11::module_& module);
void register_kalman(pybind11::module_& module);
void register_balance(pybind11::module_& module);

}  // namespace imutk::python
