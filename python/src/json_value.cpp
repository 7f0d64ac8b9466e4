#include "json_value.hpp"

#include <cstdint>

#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"

namespace py = pybind11;

namespace imutk::python {
namespace {

template <class Json>
py::object convert(const Json& value) {
  using Type = nlohmann::json::value_t;
  switch (value.type()) {
    case Type::boolean:
      return py::bool_(value.template get<bool>());
    case Type::number_integer:
      return py::int_(value.template get<std::int64_t>());
    case Type::number_unsigned:
      return py::int_(value.template get<std::uint64_t>());
    case Type::number_float:
      return py::float_(value.template get<double>());
    case Type::string: {
      // Invalid UTF-8 (a Latin-1 CSV header) becomes U+FFFD, as the commands' JSON output writes it.
      const auto& text = value.template get_ref<const std::string&>();
      return py::reinterpret_steal<py::object>(
          PyUnicode_DecodeUTF8(text.data(), static_cast<Py_ssize_t>(text.size()), "replace"));
    }
    case Type::array: {
      py::list list;
      for (const auto& item : value) list.append(convert(item));
      return list;
    }
    case Type::object: {
      py::dict dict;
      for (const auto& [key, item] : value.items()) dict[py::str(key)] = convert(item);
      return dict;
    }
    default:
      return py::none();
  }
}

}  // namespace

py::object to_python(const nlohmann::json& value) { return convert(value); }
py::object to_python(const nlohmann::ordered_json& value) { return convert(value); }

std::string json_text(const py::handle& value, const char* what, std::string& source) {
  if (py::isinstance<py::dict>(value)) {
    source = what;
    return py::module_::import("json").attr("dumps")(value).cast<std::string>();
  }
  const py::object os = py::module_::import("os");
  if (py::isinstance<py::str>(value) || py::isinstance(value, os.attr("PathLike"))) {
    source = py::str(os.attr("fspath")(value)).cast<std::string>();
    return read_file(source);
  }
  throw UsageError(std::string(what) + " must be a dict or a path to a JSON file");
}

}  // namespace imutk::python
