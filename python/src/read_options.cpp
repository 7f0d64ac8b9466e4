#include "read_options.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "imutk/core/error.hpp"
#include "imutk/io/option_text.hpp"

namespace py = pybind11;

namespace imutk::python {
namespace {

constexpr const char* accepted = "columns, variable, time_column, time_unit, rate, scale, units, accept_gaps, "
                                 "strict_gaps, topic, message, time_source";

template <class T>
T cast(const py::handle& value, const std::string& key, const char* expected) {
  try {
    return value.cast<T>();
  } catch (const py::cast_error&) {
    throw UsageError("read_log: " + key + " must be " + expected);
  }
}

double positive(const py::handle& value, const std::string& key) {
  const auto number = cast<double>(value, key, "a number");
  if (!std::isfinite(number) || number <= 0.0)
    throw UsageError("read_log: " + key + " must be a positive finite number");
  return number;
}

}  // namespace

io::ReadOptions read_options(const py::dict& keywords) {
  io::ReadOptions read;
  read.keep_gaps = true;  // as allan-variance: a log with gaps is kept whole and analysed across them
  for (const auto& [name, value] : keywords) {
    const auto key = name.cast<std::string>();
    if (value.is_none()) continue;
    if (key == "columns") {
      read.columns = py::isinstance<py::str>(value)
                         ? std::vector<std::string>{value.cast<std::string>()}
                         : cast<std::vector<std::string>>(value, key, "a list of channel names");
    } else if (key == "variable") {
      read.variable = cast<std::string>(value, key, "a string");
    } else if (key == "time_column") {
      read.time_column = cast<std::string>(value, key, "a string");
    } else if (key == "time_unit") {
      read.time_unit = io::parse_time_unit(cast<std::string>(value, key, "s, ms, us or ns"));
    } else if (key == "rate") {
      read.rate_hz = positive(value, key);
    } else if (key == "scale") {
      if (py::isinstance<py::str>(value)) {
        io::parse_scale(value.cast<std::string>(), read);
      } else if (py::isinstance<py::dict>(value)) {
        for (const auto& [channel, factor] : value.cast<py::dict>())
          read.channel_scale[cast<std::string>(channel, key, "a dict of channel names")] =
              positive(factor, "scale[" + py::str(channel).cast<std::string>() + "]");
      } else {
        read.scale = positive(value, key);
      }
    } else if (key == "units") {
      if (py::isinstance<py::dict>(value))
        read.channel_units = cast<std::map<std::string, std::string>>(value, key, "a dict of channel: unit");
      else
        read.units = cast<std::string>(value, key, "a unit string or a dict of channel: unit");
    } else if (key == "accept_gaps") {
      read.accept_gaps = cast<bool>(value, key, "True or False");
    } else if (key == "strict_gaps") {
      read.keep_gaps = !cast<bool>(value, key, "True or False");  // --strict-gaps: a gap is an InputError
    } else if (key == "topic") {
      read.topic = cast<std::string>(value, key, "a string");
    } else if (key == "message") {
      read.message = cast<std::string>(value, key, "a string");
    } else if (key == "time_source") {
      read.time_source = io::parse_time_source(cast<std::string>(value, key, "header or receive"));
    } else {
      throw UsageError("read_log: unknown keyword '" + key + "' (accepted: " + accepted + ")");
    }
  }
  return read;
}

}  // namespace imutk::python
