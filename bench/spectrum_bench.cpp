// What --fit adds per channel of 1e6 samples (100 Hz, 10 000 s; issue 19's overlapping channel with a 0.56 Hz
// line): the Welch spectrum and its lines, the fit with its model average, and the whole noise analysis of one
// channel (spectrum, slope method, fit, bounds). The OADEV curve itself is computed once, outside the timing.
#include <benchmark/benchmark.h>

#include "imutk/allan/deviation.hpp"
#include "imutk/allan/estimators.hpp"
#include "imutk/allan/taus.hpp"
#include "imutk/noise/analysis.hpp"
#include "imutk/synth/generator.hpp"

namespace {

using namespace imutk;

struct Channel {
  std::vector<double> samples;
  allan::AllanCurve curve;
};

const Channel& million_sample_channel() {
  static const Channel channel = [] {
    synth::ChannelSpec spec;
    spec.units = "deg/s";
    spec.white = 0.01;
    spec.white_bandwidth_hz = 30.0;
    spec.flicker = 0.006;
    spec.random_walk = 6e-4;
    spec.gauss_markov_sigma = 0.01;
    spec.gauss_markov_tau = 30.0;
    spec.sine = 0.016;
    spec.sine_hz = 0.56;
    Channel c;
    c.samples = synth::generate_channel(spec, 100.0, 1000000, 1, 0);
    const long max_m = allan::max_averaging_factor(allan::Deviation::oadev, c.samples.size() + 1);
    const std::vector<long> factors = allan::averaging_factors("octave", 100.0, max_m, c.samples.size());
    c.curve = allan::compute(c.samples, 100.0, allan::DataType::rate, allan::Deviation::oadev, factors);
    c.curve.channel = spec.name;  // assigned from strings, not literals: GCC 12's -Wrestrict misreads those here
    c.curve.units = spec.units;
    return c;
  }();
  return channel;
}

void BM_WelchSpectrum(benchmark::State& state) {
  const Channel& c = million_sample_channel();
  for (auto _ : state) benchmark::DoNotOptimize(noise::welch_spectrum(c.samples, 100.0, "deg/s").lines.size());
}
BENCHMARK(BM_WelchSpectrum)->Unit(benchmark::kMillisecond);

void BM_FitWithModelAverage(benchmark::State& state) {
  const Channel& c = million_sample_channel();
  const noise::FitOptions options = noise::FitOptions::real_sensor();
  int solves = 0;
  for (auto _ : state) {
    const noise::FitResult r = noise::fit(c.curve, options);
    solves = r.summary.solves;
    benchmark::DoNotOptimize(r.model.terms.size());
  }
  state.counters["solves"] = solves;
}
BENCHMARK(BM_FitWithModelAverage)->Unit(benchmark::kMillisecond);

void BM_ChannelNoiseAnalysis(benchmark::State& state) {
  const Channel& c = million_sample_channel();
  noise::ChannelNoiseOptions options;
  options.fit = noise::FitOptions::real_sensor();
  for (auto _ : state) benchmark::DoNotOptimize(noise::analyse(c.curve, options, c.samples).fit.model.terms.size());
}
BENCHMARK(BM_ChannelNoiseAnalysis)->Unit(benchmark::kMillisecond);

}  // namespace
