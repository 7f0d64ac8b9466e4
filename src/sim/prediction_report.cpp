#include "imutk/sim/prediction_report.hpp"

#include <algorithm>
#include <cstdio>

namespace imutk::sim {
namespace {

using nlohmann::json;

std::string group_name(const GroupPrediction& g) {
  return qualified_name(g.scenario.group);
}

// The fall statistics are null when no run fell.
json group_json(const GroupPrediction& g) {
  json fall{{"fallen", g.time_to_fall.fallen}};
  for (const auto& [key, value] : {std::pair{"median_s", g.time_to_fall.median},
                                   std::pair{"mean_s", g.time_to_fall.mean},
                                   std::pair{"min_s", g.time_to_fall.min},
                                   std::pair{"max_s", g.time_to_fall.max}}) {
    fall[key] = g.time_to_fall.fallen > 0 ? json(value) : json();
  }
  json conditions = json::array();
  for (const GroupCondition& c : g.scenario.group.conditions) conditions.push_back({{"factor", c.factor}, {"level", c.level}});
  json out{{"name", qualified_name(g.scenario.group)},
           {"position", g.scenario.group.position},
           {"conditions", conditions},
           {"label", g.scenario.group.label},
           {"accel_angle_std_deg", g.scenario.sensors.accel.angle_std},
           {"runs", g.runs},
           {"successes", g.successes},
           {"success_rate", g.success_rate},
           {"success_ci", {g.success_ci.lo, g.success_ci.hi}},
           {"time_to_fall", fall},
           {"rms_angle_deg", g.rms_angle_deg},
           {"rms_angle_deg_std", g.rms_angle_deg_std},
           {"peak_angle_deg", g.peak_angle_deg},
           {"rms_current_a", g.rms_current_a},
           {"peak_wheel_rpm", g.peak_wheel_rpm},
           {"saturation_fraction", g.saturation_fraction},
           {"shutdown_fraction", g.shutdown_fraction}};
  // Only with kinematics, so that a prediction without positions writes what it wrote before them.
  if (const auto& arm = g.scenario.sensors.position) out["lever_arm_m"] = {arm->x, arm->y};
  return out;
}

// The options every run shared; the filter constants and sensor noise are the first placement's.
json monte_carlo_json(const BalancePrediction& p) {
  const PlacementScenario& first = p.groups.empty() ? PlacementScenario{} : p.groups.front().scenario;
  return json{{"runs_per_group", p.options.runs},
              {"duration_s", p.options.duration},
              {"seed", p.options.seed},
              {"max_initial_angle_deg", p.options.max_initial_angle_deg},
              {"confidence", p.options.confidence},
              {"success_ci_method", "Clopper-Pearson"},
              {"filter_precision", p.options.double_filter ? "double" : "float"},
              {"filter_constants",
               {{"q_angle", first.filter.q_angle}, {"q_bias", first.filter.q_bias}, {"r_measure", first.filter.r_measure}}},
              {"sensor_rate_hz", first.sensors.rate_hz},
              {"gyro",
               {{"N_deg_per_sqrt_s", first.sensors.gyro.white_density},
                {"B_deg_per_s", first.sensors.gyro.bias_instability},
                {"K_deg_per_s_sqrt_s", first.sensors.gyro.rate_random_walk},
                {"turn_on_bias_deg_per_s", first.sensors.gyro.turn_on_bias},
                {"lsb_deg_per_s", first.sensors.gyro.lsb}}},
              {"accel_wheel_acceleration_coupling_deg_per_rad_s2", first.sensors.accel.wheel_acceleration_coupling}};
}

json comparison_json(const Comparison& c) {
  return json{{"best", c.best},
              {"worst", c.worst},
              {"success_rate_difference", c.success_rate_difference},
              {"success_rate_difference_ci", {c.success_rate_difference_ci.lo, c.success_rate_difference_ci.hi}},
              {"success_rate_difference_ci_method", "Newcombe hybrid score (Wilson)"},
              {"rms_angle_difference_deg", c.rms_angle_difference_deg},
              {"rms_angle_difference_ci", {c.rms_angle_difference_ci.lo, c.rms_angle_difference_ci.hi}},
              {"rms_angle_difference_ci_method", "Welch t"}};
}

}  // namespace

json to_json(const SolverStatistics& s) {
  return json{{"steps", s.steps},
              {"rhs_evaluations", s.rhs_evaluations},
              {"jacobian_evaluations", s.jacobian_evaluations},
              {"linear_setups", s.linear_setups},
              {"nonlinear_iterations", s.nonlinear_iterations},
              {"nonlinear_convergence_failures", s.nonlinear_convergence_failures},
              {"error_test_failures", s.error_test_failures},
              {"root_evaluations", s.root_evaluations},
              {"restarts", s.restarts}};
}

json to_json(const BalancePrediction& p) {
  json groups = json::array();
  for (const GroupPrediction& g : p.groups) groups.push_back(group_json(g));
  return json{{"schema_version", balance_prediction_schema_version},
              {"plant", to_json(p.plant)},
              {"controller", to_json(p.controller)},
              {"analysis", to_json(p.analysis)},
              {"monte_carlo", monte_carlo_json(p)},
              {"groups", groups},
              {"solver", to_json(p.solver)},
              {"wall_seconds", p.wall_seconds},
              {"comparison", p.comparison ? comparison_json(*p.comparison) : json()}};
}

std::string format_table(const BalancePrediction& p) {
  std::string s;
  char line[512];
  std::snprintf(line, sizeof line, "plant %s (gear %.3g, supply %.0f V); controller %s at %.0f Hz; %d runs x %.0f s "
                "per placement, initial tilt within +-%.2f deg\n\n",
                p.plant.name.c_str(), p.plant.gear.ratio, p.plant.driver.supply_voltage,
                to_string(p.controller.kind).c_str(), p.controller.rate_hz, p.options.runs, p.options.duration,
                p.options.max_initial_angle_deg);
  s += line;
  // Only with kinematics (one position for every placement, balance-sim --imu-position): the table says where.
  if (!p.groups.empty() && p.groups.front().scenario.sensors.position) {
    const LeverArm& arm = *p.groups.front().scenario.sensors.position;
    std::snprintf(line, sizeof line, "IMU at x %.4g m, y %.4g m from the pivot (the accelerometer reads the specific "
                  "force there)\n\n", arm.x, arm.y);
    s += line;
  }
  int name_width = 14;  // the first column fits the longest group name ("E (motor disabled)")
  for (const GroupPrediction& g : p.groups) name_width = std::max(name_width, static_cast<int>(group_name(g).size()));
  std::snprintf(line, sizeof line, "%-*s %6s %8s %17s %9s %9s %9s %8s %9s %6s %6s\n", name_width, "placement", "acc sd", "success",
                "95% CI", "fall med", "rms deg", "peak deg", "rms A", "wheel rpm", "sat", "trip");
  s += line;
  for (const GroupPrediction& g : p.groups) {
    char fall[32];
    if (g.time_to_fall.fallen > 0) std::snprintf(fall, sizeof fall, "%.2f s", g.time_to_fall.median);
    else std::snprintf(fall, sizeof fall, "-");
    std::snprintf(line, sizeof line, "%-*s %6.2f %7.1f%% [%6.1f%%,%6.1f%%] %9s %9.3f %9.2f %8.3f %9.0f %5.1f%% %5.1f%%\n",
                  name_width, group_name(g).c_str(), g.scenario.sensors.accel.angle_std, 100 * g.success_rate,
                  100 * g.success_ci.lo, 100 * g.success_ci.hi, fall, g.rms_angle_deg, g.peak_angle_deg,
                  g.rms_current_a, g.peak_wheel_rpm, 100 * g.saturation_fraction, 100 * g.shutdown_fraction);
    s += line;
  }
  if (p.comparison) {
    const Comparison& c = *p.comparison;
    std::snprintf(line, sizeof line,
                  "\nbest %s vs worst %s: success rate %+.1f points [%+.1f, %+.1f]; RMS angle %+.4f deg [%+.4f, %+.4f]"
                  " (worst - best)\n",
                  c.best.c_str(), c.worst.c_str(), 100 * c.success_rate_difference,
                  100 * c.success_rate_difference_ci.lo, 100 * c.success_rate_difference_ci.hi,
                  c.rms_angle_difference_deg, c.rms_angle_difference_ci.lo, c.rms_angle_difference_ci.hi);
    s += line;
  }
  s += "\nwhy (linear model at upright):\n";
  for (const std::string& f : p.analysis.findings) s += "  - " + f + "\n";
  double saturation = 0.0, trips = 0.0;
  for (const GroupPrediction& g : p.groups) {
    saturation += g.saturation_fraction / p.groups.size();
    trips += g.shutdown_fraction / p.groups.size();
  }
  std::snprintf(line, sizeof line,
                "  - simulated: the command sat at its limit %.1f%% of the time; the driver's over-current shutdown "
                "tripped in %.1f%% of runs\n",
                100 * saturation, 100 * trips);
  s += line;
  std::snprintf(line, sizeof line, "\nCVODE: %ld steps, %ld rhs, %ld Jacobians, %ld restarts, %ld error-test failures; "
                "%.2f s wall\n",
                p.solver.steps, p.solver.rhs_evaluations, p.solver.jacobian_evaluations, p.solver.restarts,
                p.solver.error_test_failures, p.wall_seconds);
  s += line;
  return s;
}

figure::Figure prediction_figure(const BalancePrediction& p) {
  figure::Figure fig;
  figure::Panel rates;
  rates.title = "Predicted balance success (" + to_string(p.controller.kind) + ", " +
                std::to_string(static_cast<int>(p.controller.rate_hz)) + " Hz, " + p.plant.name + ")";
  rates.x_label = "placement";
  rates.y_label = "runs that stayed up [fraction of runs]";
  rates.y_range = figure::Range{-0.05, 1.05};
  rates.x_range = figure::Range{-0.5, p.groups.size() - 0.5};
  for (const GroupPrediction& g : p.groups) rates.x_categories.push_back(group_name(g));
  figure::Panel falls;
  falls.title = "Time to fall of the runs that fell (mean, bars from the first to the last fall)";
  falls.x_label = "placement";
  falls.y_label = "time to fall [s]";
  falls.x_range = rates.x_range;
  falls.x_categories = rates.x_categories;
  figure::Panel paths;
  paths.title = "Sample trajectory per placement (the same noise seed and initial tilt in each)";
  paths.x_label = "time [s]";
  paths.y_label = "tilt [deg]";
  for (std::size_t k = 0; k < p.groups.size(); ++k) {
    const GroupPrediction& g = p.groups[k];
    figure::Series point;
    point.label = group_name(g);
    point.x = {static_cast<double>(k)};
    point.y = {g.success_rate};
    point.y_lo = {g.success_ci.lo};
    point.y_hi = {g.success_ci.hi};
    point.style = figure::Style::points;
    point.color = static_cast<int>(k);
    rates.series.push_back(point);
    if (g.time_to_fall.fallen > 0) {
      figure::Series fall = point;
      fall.y = {g.time_to_fall.mean};
      fall.y_lo = {g.time_to_fall.min};
      fall.y_hi = {g.time_to_fall.max};
      falls.series.push_back(fall);
    }
    if (!g.samples.empty() && g.samples.front().trajectory.time.size() >= 2) {
      figure::Series path;
      path.label = group_name(g);
      path.x = g.samples.front().trajectory.time;
      path.y = g.samples.front().trajectory.angle_deg;
      path.color = static_cast<int>(k);
      // Placements whose runs coincide would hide one another: each its own dash pattern as well as colour.
      constexpr figure::Style styles[] = {figure::Style::line, figure::Style::dashed, figure::Style::dotted};
      path.style = styles[k % 3];
      paths.series.push_back(path);
    }
  }
  fig.panels.push_back(rates);
  if (!falls.series.empty()) fig.panels.push_back(falls);
  if (!paths.series.empty()) fig.panels.push_back(paths);
  fig.height_px = 420;
  return fig;
}

}  // namespace imutk::sim
