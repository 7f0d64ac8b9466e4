#include "imutk/report/prediction_section.hpp"

#include "imutk/core/error.hpp"
#include "imutk/report/format.hpp"
#include "imutk/report/placement_report.hpp"
#include "imutk/sim/prediction_report.hpp"

namespace imutk::report {
namespace {

Paragraph setup_text(const stats::PlacementStats& stats, const sim::BalancePrediction& p) {
  return Paragraph{
      "Closed-loop simulation (CVODE plant " + p.plant.name + ", the firmware's Kalman filter, " +
      sim::to_string(p.controller.kind) + " controller at " + fixed(p.controller.rate_hz, 0) +
      " Hz with a computation delay of " + std::to_string(p.controller.delay_samples) + " sample(s)), " +
      std::to_string(p.options.runs) + " runs of " + fixed(p.options.duration, 0) +
      " s per group with each group's pooled std as the accelerometer-angle noise" +
      (stats.units.empty() ? std::string(" (the signal's units are not given: taken as degrees)") : std::string()) +
      ". These are balance-sim's defaults unless the command line (Provenance) changes them."};
}

std::string percent_interval(const Interval& interval) {
  std::string text(1, '[');  // not "[" + ...: GCC 12 warns falsely (-Wrestrict) on that concatenation
  return text.append(fixed(100 * interval.lo, 1)).append(", ").append(fixed(100 * interval.hi, 1)).append("]");
}

Table outcome_table(const sim::BalancePrediction& p) {
  Table table;
  table.caption = "Predicted balance performance per placement";
  table.header = {"group", "accelerometer-angle std (deg)", "stayed up", "CI", "median fall (s)", "RMS tilt (deg)",
                  "driver trips"};
  for (const auto& g : p.groups) {
    table.rows.push_back({{qualified_name(g.scenario.group)},
                          {fixed(g.scenario.sensors.accel.angle_std, 3)},
                          {fixed(100 * g.success_rate, 1) + " %"},
                          {percent_interval(g.success_ci) + " %"},
                          {g.time_to_fall.fallen > 0 ? fixed(g.time_to_fall.median, 2) : "-"},
                          {fixed(g.rms_angle_deg, 4)},
                          {fixed(100 * g.shutdown_fraction, 1) + " %"}});
  }
  if (const auto& c = p.comparison) {
    table.note = "best " + c->best + " vs worst " + c->worst + ": success rate " +
                 fixed(100 * c->success_rate_difference, 1) + " points " +
                 percent_interval(c->success_rate_difference_ci) + ", RMS tilt " +
                 fixed(c->rms_angle_difference_deg, 4) + " deg [" + fixed(c->rms_angle_difference_ci.lo, 4) + ", " +
                 fixed(c->rms_angle_difference_ci.hi, 4) + "]";
  }
  return table;
}

}  // namespace

void require_angle_in_degrees(const std::string& units) {
  if (!units.empty() && units != "deg" && units != "degrees")
    throw UsageError("--simulate takes each group's pooled std as the accelerometer-angle noise in deg; this "
                     "study's signal is in " + units + " (give the tilt angle in deg)");
}

sim::BalancePrediction simulate_placements(const stats::PlacementStats& stats, const sim::Plant& plant,
                                           const PlacementSimulation& simulation, const ProgressCallback& progress) {
  require_angle_in_degrees(stats.units);
  const std::vector<sim::PlacementScenario> scenarios = sim::scenarios_from_placements(placement_noise(stats));
  const sim::ControllerSpec controller = sim::make_controller(simulation.controller, plant);
  return sim::predict_balance(plant, controller, scenarios, simulation.monte_carlo, progress);
}

void add_prediction_section(Document& document, const stats::PlacementStats& stats,
                            const sim::BalancePrediction& prediction) {
  Section section{"balance-prediction", "Predicted balance performance", {}};
  section.blocks.push_back(setup_text(stats, prediction));
  section.blocks.push_back(outcome_table(prediction));
  section.blocks.push_back(FigureBlock{
      "balance-prediction",
      "Share of runs that stayed up with its " + fixed(100.0 * prediction.options.confidence, 0) +
          " % Clopper-Pearson interval; the mean time to fall of the runs that fell (bars: first to last fall); the "
          "first simulated run's tilt at each placement",
      sim::prediction_figure(prediction)});
  section.blocks.push_back(Bullets{prediction.analysis.findings});
  document.insert_section(section);
  document.results["balance_prediction"] = nlohmann::ordered_json(sim::to_json(prediction));
}

}  // namespace imutk::report
