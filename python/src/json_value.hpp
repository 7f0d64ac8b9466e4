#pragma once
// A document of the library's JSON writers (noise fit, results.json, Kalman tuning, balance prediction) as Python
// dicts, lists and numbers, so that the Python objects hold exactly what the commands' files hold; and back.
#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include <string>

namespace imutk::python {

[[nodiscard]] pybind11::object to_python(const nlohmann::json& value);
[[nodiscard]] pybind11::object to_python(const nlohmann::ordered_json& value);

// A dict (or a path to a file) given where the library reads one of its JSON files: the dict as JSON text, through
// Python's json module; a str or os.PathLike: the file's text (IoError when it cannot be read). `what` names the
// argument in errors. Sets `source` to the file name, or to `what` for a dict.
[[nodiscard]] std::string json_text(const pybind11::handle& value, const char* what, std::string& source);

}  // namespace imutk::python
