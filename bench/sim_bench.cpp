// Balance simulation: one 10 s closed-loop run at 1 kHz control (LQR, CVODE held on across control instants),
// and the Monte Carlo of 6 placements x 200 runs that balance-sim does by default (thesis controller at 50 Hz,
// and the LQR at 1 kHz), on all cores.
#include <benchmark/benchmark.h>

#include "imutk/sim/monte_carlo.hpp"

namespace {

using namespace imutk::sim;

void BM_SingleRunLqr1kHz(benchmark::State& state) {
  const Plant plant{PlantParameters{}};
  const ControllerSpec lqr = lqr_controller(plant, 1000.0);
  const SensorNoise sensors = thesis_table_4_1_scenarios()[4].sensors;
  long steps = 0;
  for (auto _ : state) {
    RunOptions o;
    o.duration = 10.0;
    o.initial_angle = 0.01;
    const RunResult r = simulate_run(plant, lqr, sensors, o);
    benchmark::DoNotOptimize(r.rms_angle_deg);
    steps = r.solver.steps;
  }
  state.counters["cvode_steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_SingleRunLqr1kHz)->Unit(benchmark::kMillisecond);

void monte_carlo(benchmark::State& state, const ControllerSpec& controller, const Plant& plant) {
  MonteCarloOptions o;
  o.runs = 200;
  o.duration = 10.0;
  const auto placements = thesis_table_4_1_scenarios();
  for (auto _ : state) {
    const BalancePrediction p = predict_balance(plant, controller, placements, o);
    benchmark::DoNotOptimize(p.groups.front().success_rate);
  }
}

void BM_MonteCarlo6x200Thesis50Hz(benchmark::State& state) {
  const Plant plant{PlantParameters{}};
  monte_carlo(state, thesis_controller(), plant);
}
BENCHMARK(BM_MonteCarlo6x200Thesis50Hz)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

void BM_MonteCarlo6x200Lqr1kHz(benchmark::State& state) {
  const Plant plant{PlantParameters{}};
  monte_carlo(state, lqr_controller(plant, 1000.0), plant);
}
BENCHMARK(BM_MonteCarlo6x200Lqr1kHz)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
