// Noise-model fit of a 100-point Allan curve (log-spaced taus from 5 ms to 5.4 h, N + B + K with chi-squared
// scatter), with and without backward elimination, and the slope method on the same curve.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "imutk/noise/analysis.hpp"

namespace {

using namespace imutk;

allan::AllanCurve hundred_point_curve() {
  noise::NoiseModel truth;
  truth.units = "deg/s";
  truth.set(noise::Term::N, {noise::Estimate{0.01, 0, ""}});
  truth.set(noise::Term::B, {noise::Estimate{0.005, 0, ""}});
  truth.set(noise::Term::K, {noise::Estimate{3e-4, 0, ""}});
  const double rate = 200.0, samples = rate * 43200.0;
  std::mt19937_64 rng(1);
  allan::AllanCurve curve;
  curve.channel = "gx";
  curve.units = "deg/s";
  curve.rate_hz = rate;
  // The smallest log-spaced grid that holds 100 distinct averaging factors up to a eighth of the log.
  std::vector<double> factors;
  for (int count = 100; factors.size() < 100; ++count) {
    factors.clear();
    for (int i = 0; i < count; ++i) {
      const double m = std::round(std::pow(10.0, i * std::log10(samples / 8.0) / (count - 1)));
      if (factors.empty() || m > factors.back()) factors.push_back(m);
    }
  }
  for (double m : factors) {
    allan::AllanPoint p;
    p.m = static_cast<long>(m);
    p.tau = m / rate;
    p.edf = std::max(1.0, (3.0 * (samples - 1) / (2.0 * m) - 2.0 * (samples - 2) / samples) * 4.0 * m * m / (4.0 * m * m + 5.0));
    const double var = noise::allan_variance(truth, p.tau) * std::chi_squared_distribution<double>(p.edf)(rng) / p.edf;
    p.dev = std::sqrt(var);
    p.lo = p.dev * (1 - 1 / std::sqrt(2 * p.edf));
    p.hi = p.dev * (1 + 1 / std::sqrt(2 * p.edf));
    curve.points.push_back(p);
  }
  return curve;
}

// Times noise::fit on `curve`, with the number of points and of Ceres solves as counters.
void measure_fit(benchmark::State& state, const allan::AllanCurve& curve, const noise::FitOptions& options) {
  int solves = 0;
  for (auto _ : state) {
    const noise::FitResult r = noise::fit(curve, options);
    solves = r.summary.solves;
    benchmark::DoNotOptimize(r.model.get(noise::Term::N));
  }
  state.counters["points"] = static_cast<double>(curve.points.size());
  state.counters["solves"] = solves;
}

void BM_Fit(benchmark::State& state) {
  const allan::AllanCurve curve = hundred_point_curve();
  noise::FitOptions options;
  options.eliminate = state.range(0) != 0;
  measure_fit(state, curve, options);
}
BENCHMARK(BM_Fit)->Arg(1)->Arg(0)->ArgName("eliminate")->Unit(benchmark::kMillisecond);

// The command's default (FitOptions::real_sensor: Q,N,B,K,R,GM,GM2,LP with elimination) on one channel's octave
// curve of a 12-hour, 200 Hz log (23 points), as allan-variance --fit runs it once per channel.
void BM_FitRealSensorOctave(benchmark::State& state) {
  allan::AllanCurve full = hundred_point_curve();
  allan::AllanCurve curve = full;
  curve.points.clear();
  for (const allan::AllanPoint& p : full.points)
    if (curve.points.empty() || p.tau >= 2.0 * curve.points.back().tau * (1 - 1e-9)) curve.points.push_back(p);
  const noise::FitOptions options = noise::FitOptions::real_sensor();
  measure_fit(state, curve, options);
}
BENCHMARK(BM_FitRealSensorOctave)->Unit(benchmark::kMillisecond);

void BM_SlopeMethod(benchmark::State& state) {
  const allan::AllanCurve curve = hundred_point_curve();
  for (auto _ : state) benchmark::DoNotOptimize(noise::slope_method(curve).readings.size());
}
BENCHMARK(BM_SlopeMethod)->Unit(benchmark::kMicrosecond);

}  // namespace
