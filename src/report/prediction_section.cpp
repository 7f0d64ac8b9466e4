#include "imutk/report/prediction_section.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "imutk/core/error.hpp"
#include "imutk/report/format.hpp"
#include "imutk/report/placement_report.hpp"
#include "imutk/sim/prediction_report.hpp"
#include "imutk/sim/recording_gyro_noise.hpp"
#include "imutk/stats/placement_results_file.hpp"
#include "map_section.hpp"

namespace imutk::report {
namespace {

std::string samples_of_delay(int samples) {
  if (samples == 0) return "no computation delay";
  return std::string("a computation delay of ").append(std::to_string(samples)).append(samples == 1 ? " sample" : " samples");
}

std::string controller_text(const sim::ControllerSpec& c) {
  return "the " + sim::to_string(c.kind) + " controller at " + fixed(c.rate_hz, 0) + " Hz with " +
         samples_of_delay(c.delay_samples);
}

Paragraph setup_text(const stats::PlacementStats& stats, const sim::BalancePrediction& p, bool kinematics) {
  return Paragraph{
      "Closed-loop simulation (CVODE plant " + p.plant.name + ", the firmware's Kalman filter, " +
      controller_text(p.controller) + "): " + std::to_string(p.options.runs) + " runs of " +
      fixed(p.options.duration, 0) + " s per group with each group's pooled std as the accelerometer-angle noise" +
      (kinematics ? std::string(" and, where the group has a position, the accelerometer reading the specific force "
                                "at that position (lever arm)")
                  : std::string()) +
      (stats.units.empty() ? std::string(" (the signal's units are not given: taken as degrees)") : std::string()) +
      ". These are balance-sim's defaults unless the command line (Provenance) changes them."};
}

std::string percent_interval(const Interval& interval) {
  std::string text(1, '[');  // not "[" + ...: GCC 12 warns falsely (-Wrestrict) on that concatenation
  return text.append(fixed(100 * interval.lo, 1)).append(", ").append(fixed(100 * interval.hi, 1)).append("]");
}

Table outcome_table(const sim::BalancePrediction& p) {
  Table table;
  table.caption = "Predicted balance performance per placement (" + controller_text(p.controller) + ")";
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

// The key of a controller's section and results entry: the first is "balance-prediction" as before.
std::string suffix(const sim::ControllerSpec& c, std::size_t index) {
  if (index == 0) return "";
  std::string text(1, '-');  // not "-" + ...: GCC 12 warns falsely (-Wrestrict) on that concatenation
  return text.append(sim::to_string(c.kind)).append("-").append(fixed(c.rate_hz, 0)).append("hz");
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> items;
  std::istringstream in(text);
  for (std::string item; std::getline(in, item, ',');) items.push_back(item);
  return items;
}

// The position of each group: the manifest's, else the positions file's entry for its placement.
std::optional<std::array<double, 3>> group_position(const stats::GroupStats& g, const PlacementSimulation& s) {
  if (g.position_m) return g.position_m;
  if (s.positions)
    if (const sim::PlacementPosition* p = s.positions->find(g.placement)) return p->position_m;
  return std::nullopt;
}

// The field's data: the groups of the main comparison (placements at the same condition levels) with a position.
std::vector<sim::FieldSample> field_samples(const stats::PlacementStats& stats, const PlacementSimulation& s) {
  std::vector<sim::FieldSample> out;
  if (stats.across.empty()) return out;
  for (const auto& g : stats.groups) {
    const auto& compared = stats.across.front().groups;
    const auto position = group_position(g, s);
    if (!position || std::find(compared.begin(), compared.end(), g.name) == compared.end()) continue;
    double sum = 0.0, sum2 = 0.0;
    for (const auto& r : g.recordings) {
      sum += std::log(r.std);
      sum2 += std::log(r.std) * std::log(r.std);
    }
    const double n = static_cast<double>(g.recordings.size());
    const double variance = n > 1 ? (sum2 - sum * sum / n) / (n - 1) : 0.0;
    out.push_back({g.name, {(*position)[0], (*position)[1]}, g.pooled.value, std::max(0.0, variance) / n});
  }
  return out;
}

}  // namespace

SimulationSource simulation_source(const stats::Manifest& manifest, const std::string& plant_option,
                                   const std::string& gyro_option) {
  const std::filesystem::path base =
      manifest.path.has_parent_path() ? manifest.path.parent_path() : std::filesystem::path(".");
  SimulationSource source;
  if (!plant_option.empty()) source.plant = plant_option;
  else if (!manifest.plant.empty()) source.plant = base / manifest.plant;
  else
    throw UsageError("--simulate needs the robot it simulates: give --sim-plant FILE (data/plants/thesis-text.json is "
                     "the thesis cube) or a \"plant\" entry in the manifest");
  if (!std::filesystem::is_regular_file(source.plant))
    throw UsageError("--simulate: no plant file " + source.plant.string());
  if (!gyro_option.empty()) source.gyro = sim::choose_gyro_noise(gyro_option);
  else if (!manifest.gyro_noise.empty()) source.gyro = sim::choose_gyro_noise(manifest.gyro_noise, base);
  else if (auto fitted = sim::gyro_noise_from_recordings(manifest)) source.gyro = std::move(*fitted);
  else
    throw UsageError("--simulate needs the study's own gyro noise: give --sim-gyro-noise FIT.json[:CHANNEL] "
                     "(allan-variance --fit of the study's gyro) or N=..,B=..,K=.. (deg/s units), a \"gyro_noise\" "
                     "entry in the manifest, or recordings that name their \"gyro\" channels");
  return source;
}

std::vector<sim::ControllerChoice> controller_choices(const std::string& kinds, const std::string& rates,
                                                      int delay_samples) {
  const std::vector<std::string> names = split(kinds), rate_texts = split(rates);
  if (names.empty()) throw UsageError("--sim-controller: give thesis, pid or lqr (or a list: thesis,lqr)");
  if (rate_texts.size() != 1 && rate_texts.size() != names.size())
    throw UsageError("--sim-rate: give one rate, or one per controller of --sim-controller (" +
                     std::to_string(names.size()) + ")");
  std::vector<sim::ControllerChoice> out;
  for (std::size_t k = 0; k < names.size(); ++k) {
    sim::ControllerChoice c;
    c.kind = sim::controller_kind(names[k]);
    const std::string& rate = rate_texts[rate_texts.size() == 1 ? 0 : k];
    try {
      std::size_t used = 0;
      c.rate_hz = std::stod(rate, &used);
      if (used != rate.size() || !(c.rate_hz > 0.0) || !std::isfinite(c.rate_hz)) throw std::invalid_argument(rate);
    } catch (const std::exception&) {
      throw UsageError("--sim-rate: '" + rate + "' is not a positive number of Hz");
    }
    c.delay_samples = delay_samples;
    out.push_back(c);
  }
  return out;
}

void require_angle_in_degrees(const std::string& units) {
  if (!units.empty() && units != "deg" && units != "degrees")
    throw UsageError("--simulate takes each group's pooled std as the accelerometer-angle noise in deg; this "
                     "study's signal is in " + units + " (give the tilt angle in deg)");
}

PlacementPrediction simulate_placements(const stats::PlacementStats& stats, const sim::Plant& plant,
                                        const PlacementSimulation& simulation, const ProgressCallback& progress) {
  require_angle_in_degrees(stats.units);
  sim::SensorNoise base;
  base.gyro = simulation.gyro.noise;
  std::vector<sim::PlacementScenario> scenarios = sim::scenarios_from_placements(stats::placement_noise(stats), base);
  PlacementPrediction out;
  for (std::size_t g = 0; g < stats.groups.size(); ++g)
    if (const auto position = group_position(stats.groups[g], simulation)) {
      scenarios[g].sensors.position = sim::LeverArm{(*position)[0], (*position)[1]};
      const sim::PlacementPosition* entry =
          simulation.positions && !stats.groups[g].position_m ? simulation.positions->find(stats.groups[g].placement)
                                                              : nullptr;
      out.position_sources.push_back(stats.groups[g].name + ": " +
                                     (entry ? entry->source + " (" + simulation.positions->file + ")" : "the manifest"));
    }
  std::vector<sim::MeasuredPlacement> measured;
  if (simulation.map) {
    std::vector<sim::FieldSample> samples = field_samples(stats, simulation);
    if (samples.size() < 2)
      throw UsageError("--map interpolates the vibration field from the measured placements' positions: " +
                       std::to_string(samples.size()) + " of the main comparison's placements have one; give "
                       "\"position\" in the manifest or --positions FILE");
    out.field.emplace(std::move(samples), stats.confidence);
    for (const sim::FieldSample& s : out.field->samples()) measured.push_back({s.name, s.position, s.std_deg});
  }
  const double share = 1.0 / static_cast<double>(simulation.controllers.size() * (simulation.map ? 2 : 1));
  double done = 0.0;
  const auto stage = [&](double from) -> ProgressCallback {
    if (!progress) return {};
    return [&progress, from, share](double f, std::string_view what) { progress(from + share * f, what); };
  };
  for (const sim::ControllerChoice& choice : simulation.controllers) {
    const sim::ControllerSpec controller = sim::make_controller(choice, plant);
    out.predictions.push_back(sim::predict_balance(plant, controller, scenarios, simulation.monte_carlo, stage(done)));
    done += share;
    if (!simulation.map) continue;
    sim::PlacementMapOptions map = *simulation.map;
    if (map.reference.empty()) {  // the quietest measured placement: what the map has to beat
      const auto quietest = std::min_element(measured.begin(), measured.end(),
                                             [](const auto& a, const auto& b) { return a.std_deg < b.std_deg; });
      if (quietest != measured.end()) map.reference = quietest->name;
    }
    out.maps.push_back(sim::map_placements(plant, controller, *out.field, base, measured, map, stage(done)));
    done += share;
  }
  return out;
}

void add_prediction_section(Document& document, const stats::PlacementStats& stats,
                            const PlacementPrediction& prediction, const PlacementSimulation& simulation) {
  const sim::BalancePrediction& first = prediction.predictions.front();
  // The report's first paragraph: which robot and which gyro were simulated.
  Paragraph robot{"Balance predicted on the plant " + first.plant.name + " (" + simulation.plant_file.string() +
                  ") with the gyro noise " + sim::describe(simulation.gyro.noise) + " (" + simulation.gyro.source +
                  ")" +
                  (prediction.position_sources.empty()
                       ? std::string("; no group has a position, so the accelerometer reads the true tilt (no lever "
                                     "arm).")
                       : std::string("; the accelerometer reads the specific force at each group's position (")
                             .append(std::to_string(prediction.position_sources.size()))
                             .append(" groups; Predicted balance performance)."))};
  if (!document.sections.empty())
    document.sections.front().blocks.insert(document.sections.front().blocks.begin(), robot);
  for (std::size_t k = 0; k < prediction.predictions.size(); ++k) {
    const sim::BalancePrediction& p = prediction.predictions[k];
    const std::string key = suffix(p.controller, k);
    Section section{"balance-prediction" + key,
                    "Predicted balance performance" + (prediction.predictions.size() > 1
                                                           ? ": " + sim::to_string(p.controller.kind) + " at " +
                                                                 fixed(p.controller.rate_hz, 0) + " Hz"
                                                           : std::string()),
                    {}};
    section.blocks.push_back(setup_text(stats, p, !prediction.position_sources.empty()));
    if (k == 0 && !prediction.position_sources.empty()) section.blocks.push_back(Bullets{prediction.position_sources});
    section.blocks.push_back(outcome_table(p));
    section.blocks.push_back(FigureBlock{
        "balance-prediction" + key,
        "Share of runs that stayed up with its " + fixed(100.0 * p.options.confidence, 0) +
            " % Clopper-Pearson interval; the mean time to fall of the runs that fell (bars: first to last fall); the "
            "first simulated run's tilt at each placement",
        sim::prediction_figure(p)});
    section.blocks.push_back(Bullets{p.analysis.findings});
    document.insert_section(section);
    std::string results_key = "balance_prediction" + key;
    std::replace(results_key.begin(), results_key.end(), '-', '_');
    document.results[results_key] = nlohmann::ordered_json(sim::to_json(p));
    if (k < prediction.maps.size()) add_map_section(document, prediction.maps[k], *prediction.field, key);
  }
}

}  // namespace imutk::report
