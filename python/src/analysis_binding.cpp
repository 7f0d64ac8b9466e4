// imutk.analyse: what `allan-variance LOG --format json [--fit]` computes, from a path or a Log, returned as the
// same document (noise/fit_file.hpp's to_json, so the values are the JSON's to the last digit). The GIL is released
// while the library reads and computes; `threads` is the worker count of the read, allan::compute_all and the noise
// analysis (0: every core).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "json_value.hpp"
#include "log_binding.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/parallel.hpp"
#include "imutk/allan/batch.hpp"
#include "imutk/allan/taus.hpp"
#include "imutk/noise/curve_noise.hpp"
#include "imutk/noise/fit_file.hpp"

namespace py = pybind11;

namespace imutk::python {
namespace {

struct Request {
  allan::BatchOptions batch;
  allan::DataType data_type = allan::DataType::rate;
  std::string noise_id;
  std::optional<noise::ChannelNoiseOptions> noise;
};

std::optional<double> fit_bound(const py::handle& value, const char* side) {
  if (value.is_none()) return std::nullopt;
  const auto seconds = value.cast<double>();
  if (!std::isfinite(seconds) || seconds <= 0.0)
    throw UsageError(std::string("fit_range: ") + side + " must be a positive number of seconds or None");
  return seconds;
}

// The options checked as allan-variance checks them, before the log is read.
Request make_request(const std::vector<std::string>& deviations, const std::string& data_type, const std::string& taus,
                     double confidence, const std::string& noise_id, bool fit, const std::string& terms,
                     const py::object& fit_range, std::size_t threads) {
  Request request;
  request.batch.deviations.clear();
  for (const auto& name : deviations) {
    const auto deviation = allan::parse_deviation(name);
    auto& chosen = request.batch.deviations;
    if (std::find(chosen.begin(), chosen.end(), deviation) == chosen.end()) chosen.push_back(deviation);
  }
  if (request.batch.deviations.empty()) throw UsageError("deviations: give at least one name");
  if (!(confidence > 0.0 && confidence < 1.0)) throw UsageError("confidence must be in (0, 1)");
  request.batch.taus = allan::TauGrid::parse(taus);
  request.batch.deviation.confidence = confidence;
  request.batch.deviation.noise_id = allan::parse_noise_id_rule(noise_id);
  request.batch.threads = threads;
  request.data_type = allan::parse_data_type(data_type);
  request.noise_id = noise_id;
  if (!fit) {
    if (!fit_range.is_none()) throw UsageError("fit_range needs fit=True");
    return request;
  }
  const auto& chosen = request.batch.deviations;
  if (std::none_of(chosen.begin(), chosen.end(),
                   [](allan::Deviation d) { return d == allan::Deviation::adev || d == allan::Deviation::oadev; }))
    throw UsageError("fit=True needs adev or oadev among the deviations (the IEEE 952 model is the Allan variance)");
  auto& options = request.noise.emplace();
  options.fit = noise::FitOptions::real_sensor();
  options.fit.terms = noise::parse_terms(terms);
  if (!fit_range.is_none()) {
    const auto range = fit_range.cast<py::tuple>();
    if (range.size() != 2) throw UsageError("fit_range must be (tmin, tmax), either side None");
    options.fit.tau_min = fit_bound(range[0], "tmin");
    options.fit.tau_max = fit_bound(range[1], "tmax");
    options.fit.raise_tau_min_when_poor = !options.fit.tau_min;  // a bound the caller gives is kept
    if (options.fit.tau_min && options.fit.tau_max && *options.fit.tau_min >= *options.fit.tau_max)
      throw UsageError("fit_range: tmin must be below tmax");
  }
  return request;
}

py::object analyse(const py::handle& log_or_path, const std::vector<std::string>& deviations,
                   const std::string& data_type, const std::string& taus, double confidence,
                   const std::string& noise_id, bool fit, const std::string& terms, const py::object& fit_range,
                   std::size_t threads, const py::kwargs& read_keywords) {
  const Request request =
      make_request(deviations, data_type, taus, confidence, noise_id, fit, terms, fit_range, threads);
  py::object keep_alive;
  const LogHandle& handle = log_argument(log_or_path, read_keywords, threads, keep_alive);
  const io::ImuLog& log = handle.log;
  if (!(log.rate_hz > 0.0))
    throw UsageError("'" + log.source + "' has no time column to derive the sample rate from: give rate=HZ");
  noise::FitFile file;
  {
    py::gil_scoped_release release;
    const DefaultThreads scope(threads);  // the noise analysis' loops too, not only compute_all's
    const auto start = std::chrono::steady_clock::now();
    std::vector<allan::ChannelInput> channels;
    for (const auto& channel : log.channels)
      channels.push_back({channel.name, channel.units, channel.samples, log.rate_hz, request.data_type, log.breaks});
    const auto curves = allan::compute_all(channels, request.batch);
    std::vector<std::optional<noise::ChannelNoise>> analyses;
    if (request.noise) analyses = noise::curve_noise(curves, *request.noise, channels);
    const double compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    file.input = allan::describe_input(log.source, log, handle.read_s, compute_s);
    file.confidence = confidence;
    for (std::size_t i = 0; i < curves.size(); ++i)
      file.results.push_back(
          noise::fit_file_result(curves[i], request.noise_id, i < analyses.size() ? analyses[i] : std::nullopt));
  }
  return to_python(noise::to_json(file));
}

}  // namespace

void register_analysis(py::module_& module) {
  module.def("analyse", &analyse, py::arg("log"), py::arg("deviations") = std::vector<std::string>{"oadev"},
             py::arg("data_type") = "rate", py::arg("taus") = "octave", py::arg("confidence") = 0.683,
             py::arg("noise_id") = "monotone", py::arg("fit") = false, py::arg("terms") = "Q,N,B,K,R,GM,GM2,LP",
             py::arg("fit_range") = py::none(), py::arg("threads") = 0,
             "allan-variance's analysis of a log (path or Log) as its JSON document (a dict).");
}

}  // namespace imutk::python
