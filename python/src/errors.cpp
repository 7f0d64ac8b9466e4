// The library's typed errors as the Python classes of imutk/errors.py, whose exit_code matches the commands':
// UsageError 2, InputError 3 (with file, line, column), IoError 4, ComputationError and any other imutk::Error 1.
#include <exception>
#include <string>

#include "bindings.hpp"
#include "imutk/core/error.hpp"

namespace py = pybind11;

namespace imutk::python {
namespace {

// Raises errors.<name>(message) with the given attributes set.
void raise(const char* name, const std::string& message, const py::dict& attributes = {}) {
  const py::object type = py::module_::import("imutk.errors").attr(name);
  py::object error = type(message);
  for (const auto& [key, value] : attributes) py::setattr(error, key, value);
  PyErr_SetObject(type.ptr(), error.ptr());
}

}  // namespace

void register_errors(py::module_&) {
  py::register_exception_translator([](std::exception_ptr pointer) {
    if (!pointer) return;
    try {
      std::rethrow_exception(pointer);
    } catch (const UsageError& e) {
      raise("UsageError", e.what());
    } catch (const InputError& e) {
      py::dict where;
      where["file"] = e.file();
      where["line"] = e.line();
      where["column"] = e.column();
      raise("InputError", e.what(), where);
    } catch (const IoError& e) {
      raise("IoError", e.what());
    } catch (const ComputationError& e) {
      raise("ComputationError", e.what());
    } catch (const Error& e) {
      raise("Error", e.what());
    }
  });
}

}  // namespace imutk::python
