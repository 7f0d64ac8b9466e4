#include "imutk/sim/monte_carlo.hpp"

#include <algorithm>
#include <atomic>
#include <boost/math/distributions/beta.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <chrono>
#include <cmath>
#include <random>

#include "imutk/core/angle.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/parallel.hpp"
#include "imutk/stats/descriptive.hpp"
#include "imutk/stats/thesis_table.hpp"

namespace imutk::sim {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// stats' mean and sample variance, with 0 where they are undefined (no runs fell; a single run).
double mean(const std::vector<double>& v) { return v.empty() ? 0.0 : stats::mean_of(v); }
double variance(const std::vector<double>& v) { return v.size() < 2 ? 0.0 : stats::sample_variance_of(v); }

GroupPrediction summarise(const PlacementScenario& scenario, const std::vector<RunResult>& runs,
                          const MonteCarloOptions& o) {
  GroupPrediction g;
  g.scenario = scenario;
  g.runs = static_cast<int>(runs.size());
  std::vector<double> falls, rms;
  for (const RunResult& r : runs) {
    if (r.stayed_up) ++g.successes; else falls.push_back(r.time_to_fall);
    rms.push_back(r.rms_angle_deg);
    g.outcomes.push_back({r.stayed_up, r.time_to_fall, r.rms_angle_deg});
    g.peak_angle_deg += r.peak_angle_deg;
    g.rms_current_a += r.rms_current;
    g.peak_wheel_rpm += r.peak_wheel_rpm;
    g.saturation_fraction += r.saturation_fraction;
    g.shutdown_fraction += r.shutdown ? 1.0 : 0.0;
  }
  const double n = g.runs;
  g.success_rate = g.successes / n;
  g.success_ci = clopper_pearson(g.successes, g.runs, o.confidence);
  g.rms_angle_deg = mean(rms);
  g.rms_angle_deg_std = std::sqrt(variance(rms));
  g.peak_angle_deg /= n;
  g.rms_current_a /= n;
  g.peak_wheel_rpm /= n;
  g.saturation_fraction /= n;
  g.shutdown_fraction /= n;
  if (!falls.empty()) {
    std::sort(falls.begin(), falls.end());
    g.time_to_fall.fallen = static_cast<int>(falls.size());
    const std::size_t m = falls.size();
    g.time_to_fall.median = m % 2 ? falls[m / 2] : 0.5 * (falls[m / 2 - 1] + falls[m / 2]);
    g.time_to_fall.mean = mean(falls);
    g.time_to_fall.min = falls.front();
    g.time_to_fall.max = falls.back();
  }
  for (int k = 0; k < std::min(o.sample_trajectories, g.runs); ++k) g.samples.push_back(runs[k]);
  return g;
}

Comparison compare(const std::vector<GroupPrediction>& groups, const std::vector<std::vector<double>>& rms,
                   double confidence) {
  auto better = [&](std::size_t a, std::size_t b) {  // true when a is better than b
    if (groups[a].successes * groups[b].runs != groups[b].successes * groups[a].runs) {
      return groups[a].success_rate > groups[b].success_rate;
    }
    return groups[a].rms_angle_deg < groups[b].rms_angle_deg;
  };
  std::size_t best = 0, worst = 0;
  for (std::size_t k = 1; k < groups.size(); ++k) {
    if (better(k, best)) best = k;
    if (better(worst, k)) worst = k;
  }
  Comparison c;
  c.best = qualified_name(groups[best].scenario.group);
  c.worst = qualified_name(groups[worst].scenario.group);
  c.success_rate_difference = groups[best].success_rate - groups[worst].success_rate;
  c.success_rate_difference_ci = newcombe_difference(groups[best].successes, groups[best].runs,
                                                     groups[worst].successes, groups[worst].runs, confidence);
  // Welch's interval for the difference of mean RMS angles. Not stats::welch_test: that one refuses a single run or
  // no spread (here the interval is then a point) and takes the variance as a squared std and the quantile of the
  // complement, which would move the published intervals in their 16th digit.
  const std::vector<double>& a = rms[worst];
  const std::vector<double>& b = rms[best];
  c.rms_angle_difference_deg = mean(a) - mean(b);
  const double va = variance(a) / a.size(), vb = variance(b) / b.size();
  const double se = std::sqrt(va + vb);
  if (se > 0.0 && a.size() > 1 && b.size() > 1) {
    const double dof = (va + vb) * (va + vb) / (va * va / (a.size() - 1.0) + vb * vb / (b.size() - 1.0));
    const double t = boost::math::quantile(boost::math::students_t(dof), 0.5 + 0.5 * confidence);
    c.rms_angle_difference_ci = {c.rms_angle_difference_deg - t * se, c.rms_angle_difference_deg + t * se};
  } else {
    c.rms_angle_difference_ci = {c.rms_angle_difference_deg, c.rms_angle_difference_deg};
  }
  return c;
}

// Refuses, before any run starts, options out of range and a prediction over the budget of steps.
void check_prediction(const ControllerSpec& controller, const std::vector<PlacementScenario>& placements,
                      const MonteCarloOptions& o) {
  if (placements.empty()) throw UsageError("predict_balance: no placements");
  if (o.runs < 1) throw UsageError("predict_balance: runs must be >= 1");
  if (!(o.duration > 0.0)) throw UsageError("predict_balance: duration must be positive");
  if (!(o.confidence > 0.0 && o.confidence < 1.0)) throw UsageError("predict_balance: confidence must be in (0, 1)");
  if (!(std::abs(o.max_initial_angle_deg) <= 90.0))
    throw UsageError("the initial tilt must be within +-90 deg, not " + std::to_string(o.max_initial_angle_deg));
  RunOptions limits;
  limits.duration = o.duration;
  for (const PlacementScenario& placement : placements) check_run_limits(controller, placement.sensors, limits);
  if (!std::isfinite(o.max_total_steps) || !(o.max_total_steps > 0.0))
    throw UsageError("the limit of steps over all runs (balance-sim --max-steps) must be a positive finite number");
  double total_steps = 0.0;
  for (const PlacementScenario& placement : placements)
    total_steps += static_cast<double>(o.runs) * (limits.duration + limits.hold_time) *
                   std::max(controller.rate_hz, placement.sensors.rate_hz);
  if (!(total_steps <= o.max_total_steps))
    throw UsageError("the prediction would simulate " + std::to_string(std::llround(std::min(total_steps, 9e18))) +
                     " steps, more than the limit of " + std::to_string(std::llround(std::min(o.max_total_steps, 9e18))) +
                     "; use fewer runs or a shorter duration, or raise the limit (balance-sim --max-steps)");
}

// Run r draws the same noise seed and initial tilt at every placement (common random numbers), so differences
// between placements are not differences of luck.
RunOptions run_options(const MonteCarloOptions& o, std::size_t r, const kalman::FilterConstants<double>& filter) {
  RunOptions ro;
  ro.duration = o.duration;
  ro.seed = splitmix64(o.seed * 0x100000001B3ULL + r);
  std::mt19937_64 angle_rng(splitmix64(ro.seed ^ 0xA5A5A5A5A5A5A5A5ULL));
  std::uniform_real_distribution<double> angle(-o.max_initial_angle_deg, o.max_initial_angle_deg);
  ro.initial_angle = deg_to_rad(angle(angle_rng));
  ro.double_filter = o.double_filter;
  ro.filter = filter;
  ro.solver = o.solver;
  ro.record_trajectory = static_cast<int>(r) < o.sample_trajectories;
  return ro;
}

}  // namespace

std::vector<PlacementScenario> thesis_table_4_1_scenarios(const SensorNoise& base) {
  std::vector<PlacementScenario> out;
  // Named as the study names them: the condition only where it is not the first row's (the reference level).
  const std::string reference = stats::thesis_table_4_1.front().condition.level;
  for (const stats::PublishedPlacement& r : stats::thesis_table_4_1) {
    PlacementScenario s{{r.position, r.label, {}}, base, {}};
    if (r.condition.level != reference) s.group.conditions.push_back({r.condition.factor, r.condition.level});
    s.sensors.accel.angle_std = r.std_deg;
    out.push_back(s);
  }
  return out;
}

std::vector<PlacementScenario> scenarios_from_placements(const std::vector<PlacementNoise>& groups,
                                                         const SensorNoise& base) {
  std::vector<PlacementScenario> out;
  for (const PlacementNoise& g : groups) {
    PlacementScenario s{g.group, base, {}};
    s.sensors.accel.angle_std = g.angle_std.value;
    out.push_back(s);
  }
  return out;
}

Interval clopper_pearson(int k, int n, double confidence) {
  const double alpha = 1.0 - confidence;
  Interval i;
  i.lo = k == 0 ? 0.0 : boost::math::quantile(boost::math::beta_distribution<double>(k, n - k + 1), alpha / 2);
  i.hi = k == n ? 1.0 : boost::math::quantile(boost::math::beta_distribution<double>(k + 1, n - k), 1 - alpha / 2);
  return i;
}

Interval wilson(int k, int n, double confidence) {
  const double z = boost::math::quantile(boost::math::normal(), 0.5 + 0.5 * confidence);
  const double p = static_cast<double>(k) / n, z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

Interval newcombe_difference(int k1, int n1, int k2, int n2, double confidence) {
  const double p1 = static_cast<double>(k1) / n1, p2 = static_cast<double>(k2) / n2;
  const Interval w1 = wilson(k1, n1, confidence), w2 = wilson(k2, n2, confidence);
  const double d = p1 - p2;
  return {d - std::sqrt((p1 - w1.lo) * (p1 - w1.lo) + (w2.hi - p2) * (w2.hi - p2)),
          d + std::sqrt((w1.hi - p1) * (w1.hi - p1) + (p2 - w2.lo) * (p2 - w2.lo))};
}

BalancePrediction predict_balance(const Plant& plant, const ControllerSpec& controller,
                                  const std::vector<PlacementScenario>& placements, const MonteCarloOptions& o,
                                  const ProgressCallback& progress) {
  check_prediction(controller, placements, o);
  const auto start = std::chrono::steady_clock::now();
  BalancePrediction out;
  out.plant = plant.parameters();
  out.controller = controller;
  out.options = o;
  out.analysis = analyse_loop(plant, controller, placements.front().filter);

  const std::size_t groups = placements.size(), runs = static_cast<std::size_t>(o.runs);
  const std::size_t jobs = groups * runs;
  std::vector<std::vector<RunResult>> results(groups, std::vector<RunResult>(runs));
  std::atomic<std::size_t> done{0};
  parallel_for(jobs, [&](std::size_t job, std::size_t) {
    const std::size_t g = job / runs, r = job % runs;
    results[g][r] = simulate_run(plant, controller, placements[g].sensors, run_options(o, r, placements[g].filter));
    const std::size_t finished = done.fetch_add(1) + 1;
    report_progress(progress, static_cast<double>(finished) / jobs, "simulating");
  }, o.threads);

  std::vector<std::vector<double>> rms(groups);
  for (std::size_t g = 0; g < groups; ++g) {
    out.groups.push_back(summarise(placements[g], results[g], o));
    for (const RunResult& r : results[g]) {
      rms[g].push_back(r.rms_angle_deg);
      out.solver += r.solver;
    }
  }
  if (groups >= 2) out.comparison = compare(out.groups, rms, o.confidence);
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace imutk::sim
