// One deviation of one array at given averaging factors (allan::compute), for imutk/deviations.py, which builds the
// AllanTools-shaped calls on it. The GIL is released while the library computes.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "numpy_io.hpp"
#include "imutk/core/error.hpp"
#include "imutk/allan/batch.hpp"
#include "imutk/allan/deviation.hpp"
#include "imutk/allan/estimators.hpp"

namespace py = pybind11;

namespace imutk::python {
namespace {

py::dict deviation(const Samples& data, double rate_hz, const std::string& data_type, const std::string& name,
                   const std::vector<long>& factors, std::optional<double> confidence, const std::string& noise_id) {
  const auto samples = samples_of(data, "data");
  const allan::DataType type = allan::parse_data_type(data_type);
  const allan::Deviation kind = allan::parse_deviation(name);
  allan::DeviationOptions options;
  options.bounds = confidence.has_value();
  if (confidence) options.confidence = *confidence;
  options.noise_id = allan::parse_noise_id_rule(noise_id);
  allan::AllanCurve curve;
  {
    py::gil_scoped_release release;
    // As the readers refuse them for the commands: a NaN would give NaN deviations, a huge value overflowing squares.
    for (std::size_t i = 0; i < samples.size(); ++i)
      if (!(std::abs(samples[i]) <= allan::max_abs_value))
        throw InputError("data sample " + std::to_string(i) + " is " +
                         (std::isfinite(samples[i]) ? "beyond +-1e100" : "not finite"));
    curve = allan::compute(samples, rate_hz, type, kind, factors, options);
  }
  const std::size_t count = curve.points.size();
  std::vector<double> tau(count), dev(count), lo(count), hi(count), edf(count);
  std::vector<long> m(count), n(count), alpha(count);
  for (std::size_t i = 0; i < count; ++i) {
    const auto& point = curve.points[i];
    tau[i] = point.tau, dev[i] = point.dev, lo[i] = point.lo, hi[i] = point.hi, edf[i] = point.edf;
    m[i] = point.m, n[i] = point.n, alpha[i] = point.alpha;
  }
  py::dict out;
  out["tau"] = to_numpy(std::move(tau));
  out["m"] = to_numpy(std::move(m));
  out["n"] = to_numpy(std::move(n));
  out["dev"] = to_numpy(std::move(dev));
  if (confidence) {
    out["lo"] = to_numpy(std::move(lo));
    out["hi"] = to_numpy(std::move(hi));
    out["alpha"] = to_numpy(std::move(alpha));
    out["edf"] = to_numpy(std::move(edf));
  }
  return out;
}

}  // namespace

void register_deviations(py::module_& module) {
  module.def("deviation", &deviation, py::arg("data"), py::arg("rate_hz"), py::arg("data_type"),
             py::arg("deviation"), py::arg("factors"), py::arg("confidence") = py::none(),
             py::arg("noise_id") = "monotone",
             "One deviation at the given averaging factors: dict of numpy arrays tau, m, n, dev (and lo, hi, alpha, "
             "edf with a confidence level). data_type: rate (frequency) or angle (phase).");
  module.def(
      "max_averaging_factor",
      [](const std::string& name, std::size_t phase_samples) {
        return allan::max_averaging_factor(allan::parse_deviation(name), phase_samples);
      },
      py::arg("deviation"), py::arg("phase_samples"),
      "The largest averaging factor the toolkit computes for this deviation on that many phase samples.");
}

}  // namespace imutk::python
