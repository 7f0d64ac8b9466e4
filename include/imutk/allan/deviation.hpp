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
  // B1 at the number of averages it is computed from, and where fewer than 100 averages remain no alpha above the
  // last reliable one (identified with 100 or more averages; confidence.hpp). The Allan variance of independent
  // power-law noises is a sum of powers of tau, whose log-log slope can only grow with tau (a sum of exponentials is
  // log-convex), so for them alpha can only fall as tau grows; with few averages a rise is then a misread, such as
  // the lag-1 method's white FM read as phase noise at 30-60 averages (OADEV edf about 10x too large). A
  // Gauss-Markov bias or a periodic disturbance does make alpha rise at long taus; there the rule reads it lower,
  // which for the overlapping, modified and total deviations means wider bounds (ADEV and HDEV, whose edf rises a
  // little as alpha falls: slightly narrower ones).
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
// point keeps the alpha of the previous factor, and the monotone rule compares with earlier factors (confidence.hpp).
AllanCurve compute_from_phase(std::span<const double> phase, double rate_hz, DataType type, Deviation deviation,
                              std::span<const long> averaging_factors, const DeviationOptions& options = {},
                              const ProgressCallback& progress = {});

[[nodiscard]] std::string to_string(Deviation deviation);
// Parses "oadev", "adev", ...; throws UsageError naming the unknown name and the accepted ones.
[[nodiscard]] Deviation parse_deviation(const std::string& name);
[[nodiscard]] std::string to_string(DataType type);
[[nodiscard]] DataType parse_data_type(const std::string& name);

}  // namespace imutk::allan
