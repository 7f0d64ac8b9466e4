#include "imutk/sim/placement_map.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "imutk/core/error.hpp"
#include "imutk/stats/bootstrap.hpp"

namespace imutk::sim {
namespace {

// The field's noise at the optimum as five equal-probability levels of its predictive log-normal: the standard
// normal quantiles at the middles of the fifths (0.1, 0.3, 0.5, 0.7, 0.9); 0 is the median, the grid point itself.
constexpr std::array<double, 5> field_level_quantiles{-1.2815515655446004, -0.5244005127080407, 0.0,
                                                      0.5244005127080407, 1.2815515655446004};

double distance(const std::array<double, 2>& a, const std::array<double, 2>& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

PlacementScenario scenario_at(const std::string& name, const std::array<double, 2>& position, double std_deg,
                              const SensorNoise& base) {
  PlacementScenario s{{name, "", {}}, base, {}};
  s.sensors.accel.angle_std = std_deg;
  s.sensors.position = LeverArm{position[0], position[1]};
  return s;
}

double mean_time_up(const std::vector<RunOutcome>& outcomes, const std::vector<std::size_t>& indices) {
  double sum = 0.0;
  for (const std::size_t i : indices) sum += outcomes[i].time_to_fall;
  return sum / static_cast<double>(indices.size());
}

Interval percentile(std::vector<double> values, double confidence) {
  if (values.empty()) return {};
  std::sort(values.begin(), values.end());
  const auto at = [&](double q) {
    const double position = q * static_cast<double>(values.size() - 1);
    return values[static_cast<std::size_t>(std::lround(position))];
  };
  return {at(0.5 - 0.5 * confidence), at(0.5 + 0.5 * confidence)};
}

std::vector<std::size_t> every_run(std::size_t runs) {
  std::vector<std::size_t> indices(runs);
  for (std::size_t i = 0; i < runs; ++i) indices[i] = i;
  return indices;
}

// The best grid point, its share of first places and the region the best does not outrank in 1 - alpha/2 of the
// paired resamples.
void locate_best(const std::vector<GroupPrediction>& groups, PlacementMap& map) {
  const std::size_t n = map.points.size(), runs = groups.front().outcomes.size();
  for (std::size_t p = 1; p < n; ++p)
    if (outranks(map.points[p].score, map.points[map.best].score)) map.best = p;
  std::vector<std::size_t> indices(runs), best_outranks(n, 0);
  std::vector<double> wins(n, 0.0);
  std::vector<BalanceScore> scores(n);
  std::mt19937_64 engine(map.options.bootstrap_seed);
  for (std::size_t b = 0; b < map.options.resamples; ++b) {
    for (auto& i : indices) i = stats::resample_index(engine, runs);
    std::size_t first = 0;
    for (std::size_t p = 0; p < n; ++p) {
      scores[p] = balance_score(groups[p].outcomes, indices);
      if (outranks(scores[p], scores[first])) first = p;
    }
    wins[first] += 1.0;
    for (std::size_t p = 0; p < n; ++p)
      if (outranks(scores[map.best], scores[p])) ++best_outranks[p];
  }
  const double resamples = static_cast<double>(std::max<std::size_t>(1, map.options.resamples));
  const double alpha = 1.0 - map.options.monte_carlo.confidence;
  map.probability_best = wins[map.best] / resamples;
  for (std::size_t p = 0; p < n; ++p) {
    if (p != map.best && static_cast<double>(best_outranks[p]) >= (1.0 - alpha / 2.0) * resamples) continue;
    map.region.push_back(p);
    map.region_probability += wins[p] / resamples;
    map.region_extrapolated = map.region_extrapolated || map.points[p].noise.extrapolated;
  }
}

// The optimum against the reference on the same runs, with paired bootstrap intervals of the differences.
// `levels` are the optimum simulated at the field's equal-probability noise levels (field_levels below, the median
// the grid point itself): each bootstrap resample draws one, so the intervals carry the field's uncertainty at the
// optimum beside the Monte Carlo's.
MapGain gain_over(const std::vector<const GroupPrediction*>& levels, const GroupPrediction& reference,
                  const GroupPrediction& upper, const PlacementMap& map, const VibrationField& field,
                  const MeasuredPlacement& ref) {
  const GroupPrediction& optimum = *levels[levels.size() / 2];
  const std::size_t runs = optimum.outcomes.size();
  const std::vector<std::size_t> all = every_run(runs);
  MapGain g;
  g.reference = ref.name;
  g.distance_m = distance(map.points[map.best].position, ref.position);
  g.optimum = balance_score(optimum.outcomes, all);
  g.at_reference = balance_score(reference.outcomes, all);
  g.optimum_at_upper_noise = balance_score(upper.outcomes, all);
  const auto differences = [&](const GroupPrediction& at, const std::vector<std::size_t>& indices, double& success,
                               std::optional<double>& rms, double& fall) {
    const BalanceScore o = balance_score(at.outcomes, indices), r = balance_score(reference.outcomes, indices);
    success = (static_cast<double>(o.stayed_up) - static_cast<double>(r.stayed_up)) / static_cast<double>(o.runs);
    double sum = 0.0;
    std::size_t both = 0;
    for (const std::size_t i : indices)
      if (at.outcomes[i].stayed_up && reference.outcomes[i].stayed_up) {
        sum += reference.outcomes[i].rms_angle_deg - at.outcomes[i].rms_angle_deg;
        ++both;
      }
    rms = both > 0 ? std::optional<double>(sum / static_cast<double>(both)) : std::nullopt;
    fall = mean_time_up(at.outcomes, indices) - mean_time_up(reference.outcomes, indices);
  };
  differences(optimum, all, g.success_difference, g.rms_difference_deg, g.time_to_fall_difference_s);
  g.field_levels = static_cast<int>(levels.size());
  std::vector<double> success, rms, fall;
  std::vector<std::size_t> indices(runs);
  std::mt19937_64 engine(map.options.bootstrap_seed + 1);
  std::uniform_int_distribution<std::size_t> level(0, levels.size() - 1);
  for (std::size_t b = 0; b < map.options.resamples; ++b) {
    for (auto& i : indices) i = stats::resample_index(engine, runs);
    const GroupPrediction& at = *levels[level(engine)];
    double s = 0.0, f = 0.0;
    std::optional<double> r;
    differences(at, indices, s, r, f);
    success.push_back(s);
    fall.push_back(f);
    if (r) rms.push_back(*r);
  }
  const double confidence = map.options.monte_carlo.confidence;
  g.success_difference_ci = percentile(success, confidence);
  g.rms_difference_ci = percentile(rms, confidence);
  g.time_to_fall_difference_ci = percentile(fall, confidence);
  g.log_noise_ratio = field.log_ratio(map.points[map.best].position, ref.position);
  return g;
}

// The optimum simulated again at the top of its noise interval and at the field's other equal-probability levels,
// then its gain over measured placement m (prediction.groups holds the grid, then the measured placements).
MapGain optimum_against(const Plant& plant, const ControllerSpec& controller, const VibrationField& field,
                        const SensorNoise& base, const BalancePrediction& prediction,
                        const std::vector<MeasuredPlacement>& measured, std::size_t m, PlacementMap& map,
                        const ProgressCallback& progress) {
  const MapPoint& best = map.points[map.best];
  std::vector<PlacementScenario> again{scenario_at("optimum, upper noise", best.position, best.noise.interval.hi, base)};
  for (std::size_t k = 0; k < field_level_quantiles.size(); ++k)
    if (field_level_quantiles[k] != 0.0)
      again.push_back(scenario_at("optimum, field level " + std::to_string(k + 1), best.position,
                                  best.noise.std_deg * std::exp(field_level_quantiles[k] * best.noise.log_sd), base));
  const BalancePrediction extra = predict_balance(plant, controller, again, map.options.monte_carlo, progress);
  map.runs_simulated += again.size() * static_cast<std::size_t>(map.options.monte_carlo.runs);
  std::vector<const GroupPrediction*> levels;
  for (std::size_t k = 0, next = 1; k < field_level_quantiles.size(); ++k)
    levels.push_back(field_level_quantiles[k] == 0.0 ? &prediction.groups[map.best] : &extra.groups[next++]);
  return gain_over(levels, prediction.groups[map.points.size() + m], extra.groups.front(), map, field, measured[m]);
}

void check_map(const Plant& plant, const PlacementMapOptions& o, const std::vector<MeasuredPlacement>& measured) {
  if (!plant.parameters().body.cross_section)
    throw UsageError("the plant " + plant.parameters().name + " has no body.cross_section_m: a placement map needs "
                     "the body's cross-section (three corners, metres) in the plant file");
  if (o.columns < 1 || o.rows < 1 || o.columns > 200 || o.rows > 200)
    throw UsageError("the placement map's grid must be 1 x 1 to 200 x 200 points");
  if (o.reference.empty()) return;
  for (const MeasuredPlacement& m : measured)
    if (m.name == o.reference) return;
  throw UsageError("the map's reference placement " + o.reference + " is not a measured placement with a position");
}

}  // namespace

PlacementMap map_placements(const Plant& plant, const ControllerSpec& controller, const VibrationField& field,
                            const SensorNoise& base, const std::vector<MeasuredPlacement>& measured,
                            const PlacementMapOptions& o, const ProgressCallback& progress) {
  check_map(plant, o, measured);
  const auto start = std::chrono::steady_clock::now();
  PlacementMap map;
  map.section = *plant.parameters().body.cross_section;
  map.columns = o.columns;
  map.rows = o.rows;
  map.controller = controller;
  map.options = o;
  map.options.monte_carlo.sample_trajectories = 0;
  map.field_length_scale_m = field.length_scale();
  map.field_signal_sd = field.signal_sd();
  std::vector<PlacementScenario> scenarios;
  for (int v = 0; v < o.rows; ++v)
    for (int u = 0; u < o.columns; ++u) {
      MapPoint point;
      point.position = map.section.at((u + 0.5) / o.columns, (v + 0.5) / o.rows);
      point.noise = field.at(point.position);
      map.points.push_back(point);
      scenarios.push_back(scenario_at("grid " + std::to_string(v) + "," + std::to_string(u), point.position,
                                      point.noise.std_deg, base));
    }
  for (const MeasuredPlacement& m : measured) scenarios.push_back(scenario_at(m.name, m.position, m.std_deg, base));
  const auto stage = [&](double from, double to) -> ProgressCallback {
    if (!progress) return {};
    return [&progress, from, to](double f, std::string_view what) { progress(from + (to - from) * f, what); };
  };
  const BalancePrediction prediction =
      predict_balance(plant, controller, scenarios, map.options.monte_carlo, stage(0.0, 0.97));
  const std::vector<std::size_t> all = every_run(static_cast<std::size_t>(map.options.monte_carlo.runs));
  for (std::size_t p = 0; p < map.points.size(); ++p) {
    map.points[p].score = balance_score(prediction.groups[p].outcomes, all);
    map.points[p].success_ci = prediction.groups[p].success_ci;
    map.points[p].rms_tilt_deg = prediction.groups[p].rms_angle_deg;
  }
  for (std::size_t m = 0; m < measured.size(); ++m) {
    const GroupPrediction& g = prediction.groups[map.points.size() + m];
    map.measured.push_back({measured[m], balance_score(g.outcomes, all), g.success_ci});
  }
  locate_best(prediction.groups, map);
  map.runs_simulated = scenarios.size() * all.size();
  for (std::size_t m = 0; m < measured.size() && !o.reference.empty(); ++m)
    if (measured[m].name == o.reference)
      map.gain = optimum_against(plant, controller, field, base, prediction, measured, m, map, stage(0.97, 1.0));
  map.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return map;
}

}  // namespace imutk::sim
