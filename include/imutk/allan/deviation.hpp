#pragma once
// The Allan deviation family of NIST SP 1065 (W. J. Riley, Handbook of Frequency Stability Analysis, 2008):
// every deviation has the same call (data, rate, data type, averaging factors, options) and returns the same curve.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "imutk/core/progress.hpp"

namespace imutk::allan {

enum class Deviation { adev, oadev, mdev, hdev, ohdev, tdev, totdev };

// rate: frequency-type samples y (gyro deg/s, accelerometer m/s^2); angle: phase-type samples x (integrated rate).
enum class DataType { rate, angle };

struct AllanPoint {
  double tau = 0.0;    // seconds, m / rate
  long m = 0;          // averaging factor
  long n = 0;          // number of terms in the estimator, as Stable32 reports it
  double dev = 0.0;    // the deviation, in the data's units (TDEV: units of the phase, i.e. rate units * s)
  double lo = 0.0;     // lower bound at the requested confidence
  double hi = 0.0;     // upper bound
  int alpha = 0;       // identified power-law noise exponent of S_y(f) ~ f^alpha
  double edf = 0.0;    // equivalent degrees of freedom used for the bounds
};

struct AllanCurve {
  std::string channel;
  std::string units;
  Deviation deviation = Deviation::oadev;
  DataType data_type = DataType::rate;
  double rate_hz = 0.0;
  std::vector<AllanPoint> points;  // ascending tau; averaging factors with too few terms are left out
};

// The noise identification rule (confidence.hpp).
enum class NoiseIdRule {
  // Stable32's: lag-1 from 30 averages, below that B1 at the estimator's term count, any alpha the estimator
  // allows. Reproduces Stable32's tables, but at so few averages it cannot tell rate random walk in the overlapping
  // deviations, and it can read phase noise (alpha +1) on white- or flicker-FM rate data, whose edf is many times
  // too large: bounds too narrow.
  stable32,
  // B1 at the number of averages it is computed from, and where fewer than 100 averages remain no alpha (lag-1 or
  // B1) above the previous tau's. The Allan variance of independent power-law noises is a sum of powers of tau,
  // whose log-log slope can only grow with tau (a sum of exponentials is log-convex), so alpha can only fall as
  // tau grows. This also stops the lag-1 method's misreads of white FM as phase noise at 30-60 averages (edf
  // 10-50x too large).
  monotone,
};
[[nodiscard]] std::string to_string(NoiseIdRule rule);
[[nodiscard]] NoiseIdRule parse_noise_id_rule(const std::string& name);  // UsageError for an unknown name

struct DeviationOptions {
  double confidence = 0.683;  // two-sided confidence level of [lo, hi]
  bool bounds = true;         // identify noise and compute edf and bounds (false: dev and n only)
  NoiseIdRule noise_id = NoiseIdRule::monotone;
};

// Computes one deviation at the given averaging factors (see taus.hpp to build them).
// Throws UsageError for an invalid rate, confidence or averaging factor, InputError for too few samples.
AllanCurve compute(std::span<const double> data, double rate_hz, DataType type, Deviation deviation,
                   std::span<const long> averaging_factors, const DeviationOptions& options = {});

// The same on phase samples already formed (x in data units * s, e.g. by rate_to_phase in phase.hpp); `type` is the
// type of the original data, which decides the series the noise identification looks at. Reports the fraction of
// averaging factors done. The averaging factors should ascend: with too few averages for noise identification a
// point keeps the alpha of the previous factor (confidence.hpp).
AllanCurve compute_from_phase(std::span<const double> phase, double rate_hz, DataType type, Deviation deviation,
                              std::span<const long> averaging_factors, const DeviationOptions& options = {},
                              const ProgressCallback& progress = {});

[[nodiscard]] std::string to_string(Deviation deviation);
// Parses "oadev", "adev", ...; throws UsageError naming the unknown name and the accepted ones.
[[nodiscard]] Deviation parse_deviation(const std::string& name);
[[nodiscard]] std::string to_string(DataType type);
[[nodiscard]] DataType parse_data_type(const std::string& name);

}  // namespace imutk::allan
