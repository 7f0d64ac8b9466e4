#include "log_binding.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "bindings.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/parallel.hpp"
#include "imutk/io/log_formats.hpp"
#include "imutk/io/reader.hpp"
#include "imutk/noise/fit_file.hpp"
#include "json_value.hpp"
#include "numpy_io.hpp"
#include "read_options.hpp"

namespace py = pybind11;

namespace imutk::python {
namespace {

// threads= as the other calls take it: a non-negative int (0: every core); a bool is no count.
std::size_t thread_count(const py::object& threads) {
  if (!py::isinstance<py::int_>(threads) || py::isinstance<py::bool_>(threads) || threads.cast<long long>() < 0)
    throw UsageError("read_log: threads must be a non-negative integer (0: every core), got " +
                     py::repr(threads).cast<std::string>());
  return threads.cast<std::size_t>();
}

std::shared_ptr<LogHandle> read(const py::object& path, const py::dict& keywords, std::size_t threads) {
  const std::string name = py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
  const io::ReadOptions options = read_options(keywords);
  auto handle = std::make_shared<LogHandle>();
  py::gil_scoped_release release;
  const DefaultThreads scope(threads);  // the readers' parallel loops (text parsing) take this many workers
  const auto start = std::chrono::steady_clock::now();
  handle->log = io::read_log(name, options);
  handle->read_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return handle;
}

// A log made from arrays (copied into the library's vectors): equal lengths, finite values, a positive rate.
std::shared_ptr<LogHandle> from_arrays(const py::dict& channels, double rate_hz, const py::object& units,
                                       const std::string& source) {
  if (!std::isfinite(rate_hz) || rate_hz <= 0.0) throw UsageError("Log.from_arrays: rate_hz must be positive");
  if (channels.empty()) throw UsageError("Log.from_arrays: no channels");
  auto handle = std::make_shared<LogHandle>();
  io::ImuLog& log = handle->log;
  log.source = source;
  log.rate_hz = rate_hz;
  for (const auto& [key, value] : channels) {
    io::Channel channel;
    channel.name = py::str(key).cast<std::string>();
    const Samples array = Samples::ensure(value);
    if (!array) throw UsageError("Log.from_arrays: channel '" + channel.name + "' is not an array of numbers");
    const auto samples = samples_of(array, "channel '" + channel.name + "'");
    if (samples.empty()) throw InputError(source, 0, 0, "channel '" + channel.name + "' has no samples");
    for (std::size_t i = 0; i < samples.size(); ++i)
      if (!std::isfinite(samples[i]))
        throw InputError(source, 0, 0, "channel '" + channel.name + "' sample " + std::to_string(i) + " is not finite");
    if (!log.channels.empty() && samples.size() != log.samples())
      throw InputError(source, 0, 0, "channel '" + channel.name + "' has " + std::to_string(samples.size()) +
                                         " samples, the first channel " + std::to_string(log.samples()));
    if (py::isinstance<py::dict>(units))
      channel.units = units.cast<py::dict>().contains(key) ? py::str(units[key]).cast<std::string>() : "";
    else if (!units.is_none())
      channel.units = py::str(units).cast<std::string>();
    channel.samples.assign(samples.begin(), samples.end());
    log.channels.push_back(std::move(channel));
  }
  log.timing.segment_samples = log.samples();
  return handle;
}

// A read-only numpy view of `values`, owned by the Log object `owner`.
py::array view(const std::vector<double>& values, const py::object& owner) {
  py::array_t<double> array(static_cast<py::ssize_t>(values.size()), values.data(), owner);
  array.attr("setflags")(py::arg("write") = false);
  return array;
}

// What the commands' JSON says about the log ("input" of allan-variance --format json, without timings).
py::object metadata(const LogHandle& handle) {
  noise::FitFile file;
  file.input = allan::describe_input(handle.log.source, handle.log, handle.read_s, 0.0);
  return to_python(noise::to_json(file)["input"]);
}

}  // namespace

const LogHandle& log_argument(const py::handle& log_or_path, const py::dict& read_keywords, std::size_t threads,
                              py::object& keep_alive) {
  if (py::isinstance<LogHandle>(log_or_path)) {
    if (!read_keywords.empty()) throw UsageError("reading options were given with a Log that is already read");
    keep_alive = py::reinterpret_borrow<py::object>(log_or_path);
  } else {
    keep_alive = py::cast(read(py::reinterpret_borrow<py::object>(log_or_path), read_keywords, threads));
  }
  return keep_alive.cast<const LogHandle&>();
}

void register_log(py::module_& module) {
  py::class_<LogHandle, std::shared_ptr<LogHandle>>(module, "Log", "One IMU log: channels of samples at one rate.")
      .def_static("from_arrays", &from_arrays, py::arg("channels"), py::arg("rate_hz"), py::arg("units") = py::none(),
                  py::arg("source") = "arrays",
                  "A log from a dict of equal-length 1-D arrays (copied), the rate in Hz and units (one string or a "
                  "dict per channel).")
      .def_property_readonly("source", [](const LogHandle& h) { return h.log.source; })
      .def_property_readonly("rate_hz", [](const LogHandle& h) { return h.log.rate_hz; })
      .def_property_readonly("samples", [](const LogHandle& h) { return h.log.samples(); })
      .def_property_readonly("duration_s", [](const LogHandle& h) { return h.log.duration_s(); })
      .def_property_readonly("channel_names",
                             [](const LogHandle& h) {
                               py::list names;
                               for (const auto& c : h.log.channels) names.append(c.name);
                               return names;
                             })
      .def_property_readonly("units",
                             [](const LogHandle& h) {
                               py::dict units;
                               for (const auto& c : h.log.channels) units[py::str(c.name)] = c.units.text();
                               return units;
                             })
      .def_property_readonly(
          "channels",
          [](const py::object& self) {
            py::dict channels;
            for (const auto& c : self.cast<const LogHandle&>().log.channels) channels[py::str(c.name)] = view(c.samples, self);
            return channels;
          },
          "dict of channel name: read-only numpy view of the samples (no copy)")
      .def_property_readonly(
          "time_s",
          [](const py::object& self) -> py::object {
            const auto& time = self.cast<const LogHandle&>().log.time_s;
            if (time.empty()) return py::none();
            return view(time, self);
          },
          "seconds from the first sample (None without a time column)")
      .def_property_readonly("metadata", &metadata,
                             "timing, recording source and columns, as the commands' JSON 'input' reports them")
      .def("__len__", [](const LogHandle& h) { return h.log.samples(); })
      .def("__repr__", [](const LogHandle& h) {
        return "<imutk.Log '" + h.log.source + "': " + std::to_string(h.log.channels.size()) + " channels, " +
               std::to_string(h.log.samples()) + " samples at " + std::to_string(h.log.rate_hz) + " Hz>";
      });
  module.def(
      "read_log",
      [](const py::object& path, const py::object& threads, const py::kwargs& keywords) {
        return read(path, keywords, thread_count(threads));
      },
      py::arg("path"), py::arg("threads") = 0,
      "Reads any log the commands read (text, .gz/.zst, MAT, ROS 1/2 bags, MCAP, ULog; binary ones on a pipe are "
      "spooled) into a Log, with the GIL released. threads: the reader's workers (0: every core; MCAP's "
      "decompression pipeline always runs two). Keywords: columns, variable, time_column, time_unit, rate, scale, "
      "units, accept_gaps, strict_gaps (default False: gaps are kept and analysed across, as allan-variance), topic, "
      "message, time_source.");
  module.def(
      "log_formats",
      [] {
        py::list out;
        for (const io::LogFormatInfo& f : io::log_formats()) {
          py::dict format;
          format["name"] = std::string(f.name);
          format["description"] = std::string(f.description);
          py::list extensions;
          for (std::string_view e : f.extensions) extensions.append(std::string(e));
          format["extensions"] = extensions;
          out.append(format);
        }
        return out;
      },
      "The formats read_log knows, from io's table: [{'name', 'description', 'extensions'}] (extensions lower case "
      "with the dot).");
  module.def("log_suffixes", &io::log_suffixes,
             "Every extension of the log formats' table, lower case with the dot: the names a folder's logs end in.");
}

}  // namespace imutk::python
