// imutk._core: the library's calls with numpy arrays in and out. The public API is the imutk package
// (python/imutk/__init__.py), which imports imutk.errors before this module, so the translator finds its classes.
#include "bindings.hpp"

PYBIND11_MODULE(_core, module) {
  module.doc() = "imutk's C++ library (IMU noise analysis); use it through the imutk package";
  module.attr("__version__") = IMUTK_VERSION;
  module.attr("data_dir") = IMUTK_DATA_DIR;
  imutk::python::register_errors(module);
  imutk::python::register_deviations(module);
  imutk::python::register_log(module);
  imutk::python::register_analysis(module);
  imutk::python::register_placement(module);
  imutk::python::register_kalman(module);
  imutk::python::register_balance(module);
}
