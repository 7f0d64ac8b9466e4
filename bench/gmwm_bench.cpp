// The GMWM's speed (issue 20, item 6) and its long-log study (item 5): a 10^6-sample channel of 3 AR(1) + WN + RW
// (AR(1) at 0.5, 5 and 60 s) fitted as that model (target < 1 s) and with WVIC selection over the candidates
// (target < 5 s); a 12 h 6-axis log at 100 Hz, selection on every channel (target < 30 s); and, with
// IMUTK_GMWM_STUDY set, the coverage and consistency figures at 10^4, 10^5 and 10^6 samples the README records.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "composite_process.hpp"
#include "imutk/noise/gmwm_selection.hpp"

namespace {

using namespace imutk;

test::CompositeSpec three_ar1() {
  test::CompositeSpec s;
  s.white = 0.005;
  s.walk = 1e-4;
  s.ar1 = {{0.003, 0.5}, {0.002, 5.0}, {0.0015, 60.0}};
  return s;
}

void BM_GmwmFixedModel1e6(benchmark::State& state) {
  const std::vector<double> y = test::simulate(three_ar1(), 1'000'000, 1);
  noise::GmwmSelectionOptions options;
  options.select = false;
  options.terms = noise::parse_terms("N,K,GM,GM2,GM3");
  for (auto _ : state) benchmark::DoNotOptimize(noise::gmwm_select(y, 100.0, "g", "deg/s", options));
}
BENCHMARK(BM_GmwmFixedModel1e6)->Unit(benchmark::kMillisecond);

void BM_GmwmSelection1e6(benchmark::State& state) {
  const std::vector<double> y = test::simulate(three_ar1(), 1'000'000, 2);
  for (auto _ : state) benchmark::DoNotOptimize(noise::gmwm_select(y, 100.0, "g", "deg/s"));
}
BENCHMARK(BM_GmwmSelection1e6)->Unit(benchmark::kMillisecond);

void BM_GmwmSelection12h6Axis(benchmark::State& state) {
  std::vector<std::vector<double>> channels;
  for (int c = 0; c < 6; ++c) channels.push_back(test::simulate(three_ar1(), 12 * 3600 * 100, 10 + c));
  for (auto _ : state)
    for (const auto& y : channels) benchmark::DoNotOptimize(noise::gmwm_select(y, 100.0, "g", "deg/s"));
}
BENCHMARK(BM_GmwmSelection12h6Axis)->Unit(benchmark::kMillisecond)->Iterations(1);

// The parametric bootstrap's cost (100 replicates, the automatic choice below 10^6 samples) on the fixed model.
void BM_GmwmBootstrap(benchmark::State& state) {
  const std::vector<double> y = test::simulate(three_ar1(), static_cast<std::size_t>(state.range(0)), 3);
  noise::GmwmSelectionOptions options;
  options.select = false;
  options.terms = noise::parse_terms("N,K,GM,GM2,GM3");
  options.uncertainty = noise::GmwmUncertainty::bootstrap;
  for (auto _ : state) benchmark::DoNotOptimize(noise::gmwm_select(y, 100.0, "g", "deg/s", options));
}
BENCHMARK(BM_GmwmBootstrap)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->Iterations(1);

// The 10^6-sample study: coverage of the 3 AR(1) model, and the rms relative error at 10^4, 10^5, 10^6 samples.
void study() {
  const test::CompositeSpec spec = three_ar1();
  const noise::NoiseModel truth = spec.model();
  noise::GmwmSelectionOptions options;
  options.select = false;
  options.terms = noise::parse_terms("N,K,GM,GM2,GM3");
  options.uncertainty = noise::GmwmUncertainty::asymptotic;  // the asymptotic sigmas' study (README)
  const int seeds = 50;
  for (std::size_t n : {std::size_t{10'000}, std::size_t{100'000}, std::size_t{1'000'000}}) {
    std::printf("3 AR(1) + WN + RW, %zu samples, %d seeds: parameter, reported, 2-sigma cover, rms relative error\n", n,
                seeds);
    std::vector<noise::NoiseModel> fits;
    for (int seed = 1; seed <= seeds; ++seed)
      fits.push_back(
          noise::gmwm_select(test::simulate(spec, n, static_cast<std::uint64_t>(seed)), 100.0, "g", "", options)
              .selected.model);
    for (const auto& [term, values] : truth.terms)
      for (std::size_t p = 0; p < values.size(); ++p) {
        int reported = 0, covered = 0;
        double squares = 0.0;
        for (const noise::NoiseModel& m : fits) {
          const auto e = m.get(term, p);
          if (!e) continue;
          ++reported;
          covered += std::abs(e->value - values[p].value) <= 2.0 * e->sigma;
          squares += std::pow(e->value / values[p].value - 1.0, 2);
        }
        std::printf("  %-4s[%zu] %3d %5.0f %% %.3f\n", std::string(noise::to_string(term)).c_str(), p, reported,
                    reported ? 100.0 * covered / reported : 0.0, reported ? std::sqrt(squares / reported) : 0.0);
      }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (std::getenv("IMUTK_GMWM_STUDY")) {
    study();
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
