// Allan engine kernels on a 12-hour, 200 Hz log (8.64 M samples per channel). Run:
//   build/bench/allan_bench --benchmark_counters_tabular=true
// ns_per_sample_tau: wall time / (samples x averaging factors computed); on a busy machine compare CPU times.
#include <benchmark/benchmark.h>
#include <sys/mman.h>

#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "imutk/allan/batch.hpp"
#include "imutk/allan/confidence.hpp"
#include "imutk/allan/deviation.hpp"
#include "imutk/allan/estimators.hpp"
#include "imutk/allan/phase.hpp"
#include "imutk/allan/taus.hpp"

namespace {

using namespace imutk::allan;

constexpr std::size_t samples = 12 * 3600 * 200;
constexpr double rate_hz = 200.0;

// White rate noise plus a slow random walk and an offset, like a gyro axis (deg/s).
const std::vector<double>& channel(unsigned index) {
  static std::vector<std::vector<double>> channels(6);
  auto& data = channels.at(index);
  if (data.empty()) {
    std::mt19937_64 engine(1000 + index);
    std::normal_distribution<double> noise(0.0, 1.0);
    data.resize(samples);
    double walk = 0.0;
    for (auto& v : data) {
      walk += 1e-5 * noise(engine);
      v = 0.3 + 0.01 * noise(engine) + walk;
    }
  }
  return data;
}

const std::vector<double>& phase() {
  static const std::vector<double> x = rate_to_phase(channel(0), rate_hz);
  return x;
}

void per_sample_tau(benchmark::State& state, std::size_t taus) {
  state.counters["ns_per_sample_tau"] = benchmark::Counter(
      static_cast<double>(samples * taus) * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                                      benchmark::Counter::kInvert);
}

// The figure for one channel: OADEV, octave taus, with noise identification and bounds.
void BM_OadevOctaveWithBounds(benchmark::State& state) {
  const auto& y = channel(0);
  const auto factors = averaging_factors("octave", rate_hz, max_averaging_factor(Deviation::oadev, samples + 1), samples);
  for (auto _ : state) benchmark::DoNotOptimize(compute(y, rate_hz, DataType::rate, Deviation::oadev, factors));
  per_sample_tau(state, factors.size());
  state.counters["taus"] = static_cast<double>(factors.size());
}
BENCHMARK(BM_OadevOctaveWithBounds)->Unit(benchmark::kMillisecond)->UseRealTime();

// Every deviation, octave taus, with bounds, from rate samples.
void BM_DeviationOctaveWithBounds(benchmark::State& state) {
  const auto deviation = static_cast<Deviation>(state.range(0));
  state.SetLabel(to_string(deviation));
  const auto& y = channel(0);
  const auto factors = averaging_factors("octave", rate_hz, max_averaging_factor(deviation, samples + 1), samples);
  for (auto _ : state) benchmark::DoNotOptimize(compute(y, rate_hz, DataType::rate, deviation, factors));
  per_sample_tau(state, factors.size());
}
BENCHMARK(BM_DeviationOctaveWithBounds)->DenseRange(0, 6)->Unit(benchmark::kMillisecond)->UseRealTime();

// One kernel at one averaging factor on the phase array (no noise id, no bounds).
void BM_Kernel(benchmark::State& state) {
  const auto deviation = static_cast<Deviation>(state.range(0));
  const long m = state.range(1);
  state.SetLabel(to_string(deviation));
  const auto& x = phase();
  for (auto _ : state) benchmark::DoNotOptimize(estimate(deviation, x, m, 1.0 / rate_hz));
  per_sample_tau(state, 1);
}
BENCHMARK(BM_Kernel)->ArgsProduct({{0, 1, 2, 3, 4, 5, 6}, {1, 1024, 262144}})->Unit(benchmark::kMillisecond);

void BM_RateToPhase(benchmark::State& state) {
  const auto& y = channel(0);
  PhaseArray x;
  rate_to_phase(y, rate_hz, x);  // first touch of the array outside the timing
  for (auto _ : state) {
    rate_to_phase(y, rate_hz, x);
    benchmark::DoNotOptimize(x.data());
  }
  per_sample_tau(state, 1);
}
BENCHMARK(BM_RateToPhase)->Unit(benchmark::kMillisecond);

void BM_Lag1NoiseId(benchmark::State& state) {
  const long m = state.range(0);
  const auto& x = phase();
  for (auto _ : state) benchmark::DoNotOptimize(lag1_noise_id(x, m, DataType::rate, 2));
}
BENCHMARK(BM_Lag1NoiseId)->Arg(1)->Arg(16)->Unit(benchmark::kMillisecond);

// Six channels, OADEV octave with bounds, both cores.
void BM_ComputeAllSixChannels(benchmark::State& state) {
  std::vector<ChannelInput> inputs;
  const char* names[] = {"gx", "gy", "gz", "ax", "ay", "az"};
  for (unsigned c = 0; c < 6; ++c) inputs.push_back({names[c], "deg/s", channel(c), rate_hz});
  BatchOptions options;
  options.threads = static_cast<std::size_t>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(compute_all(inputs, options));
  const auto taus = averaging_factors("octave", rate_hz, max_averaging_factor(Deviation::oadev, samples + 1), samples);
  state.counters["ns_per_sample_tau"] = benchmark::Counter(
      static_cast<double>(6 * samples * taus.size()) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ComputeAllSixChannels)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The whole 2 MiB pages inside the buffer's capacity advised as transparent huge pages, as the text reader does
// with its columns (madvise is advice: without it the memory is ordinary pages).
void advise_huge_pages(std::vector<double>& buffer) {
  constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
  const auto begin = reinterpret_cast<std::uintptr_t>(buffer.data());
  const std::uintptr_t first = (begin + huge - 1) / huge * huge;
  const std::uintptr_t last = (begin + buffer.capacity() * sizeof(double)) / huge * huge;
  if (last > first) (void)::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

// The same through the consuming compute_all, as allan-variance calls it (issue 25): the phase is integrated in the
// samples' own buffers, so no phase array is allocated and first touched. The copies are made outside the timing.
void BM_ComputeAllSixChannelsInPlace(benchmark::State& state) {
  std::vector<ChannelInput> inputs;
  const char* names[] = {"gx", "gy", "gz", "ax", "ay", "az"};
  for (unsigned c = 0; c < 6; ++c) inputs.push_back({names[c], "deg/s", {}, rate_hz});
  BatchOptions options;
  options.threads = static_cast<std::size_t>(state.range(0));
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<std::vector<double>> buffers(6);
    for (unsigned c = 0; c < 6; ++c) {
      buffers[c].reserve(channel(c).size() + 1);  // as the text reader leaves room, and advised as it advises
      advise_huge_pages(buffers[c]);
      buffers[c].assign(channel(c).begin(), channel(c).end());
    }
    state.ResumeTiming();
    benchmark::DoNotOptimize(compute_all(inputs, std::move(buffers), options));
  }
}
BENCHMARK(BM_ComputeAllSixChannelsInPlace)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
