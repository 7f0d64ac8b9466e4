#include "map_section.hpp"

#include <algorithm>
#include <cmath>

#include "imutk/core/number_format.hpp"
#include "imutk/report/format.hpp"
#include "placement_figures.hpp"

namespace imutk::report {
namespace {

using Json = nlohmann::ordered_json;

std::string where(const std::array<double, 2>& p) {
  std::string text(1, '(');  // not "(" + ...: GCC 12 warns falsely (-Wrestrict) on that concatenation
  return text.append(fixed(p[0], 3)).append(", ").append(fixed(p[1], 3)).append(") m");
}

std::string interval_text(const Interval& i, double scale, int decimals) {
  std::string text(1, '[');  // not "[" + ...: GCC 12 warns falsely (-Wrestrict) on that concatenation
  return text.append(fixed(scale * i.lo, decimals)).append(", ").append(fixed(scale * i.hi, decimals)).append("]");
}

std::string score_text(const sim::BalanceScore& s) {
  std::string text = std::to_string(s.stayed_up) + " of " + std::to_string(s.runs) + " runs up";
  if (s.stayed_up > 0) text += ", RMS tilt while up " + fixed(s.rms_tilt_up_deg, 4) + " deg";
  if (s.stayed_up < s.runs) text += ", mean time to fall " + fixed(s.mean_time_to_fall, 3) + " s";
  return text;
}

Paragraph field_text(const sim::VibrationField& field) {
  std::string names;
  for (const auto& s : field.samples())
    names += (names.empty() ? "" : ", ") + s.name + " " + fixed(s.std_deg, 3) + " deg at " + where(s.position);
  return Paragraph{
      "Vibration field: Gaussian-process regression (kriging with an unknown constant mean) of the log pooled std over "
      "the cross-section, from the " + std::to_string(field.samples().size()) + " placements of the main comparison "
      "with a position (" + names + "); each placement weighted by the spread of its recordings' stds. The "
      "covariance's length scale (" + fixed(100 * field.length_scale(), 1) + " cm) and size (sd of the log std " +
      fixed(field.signal_sd(), 3) + ") were chosen by the restricted marginal likelihood. Far from the measurements "
      "the field returns to its mean (" + fixed(field.mean_std_deg(), 3) + " deg) and its interval widens; points "
      "outside the hull of the measured positions are extrapolations, drawn outside the dashed outline. The field is "
      "an interpolation rather than a decay from the motor because the data do not fall with distance from it in the "
      "founding study (E beside the motor is the quietest, A at the outer corner the loudest)."};
}

std::vector<std::string> answer(const sim::PlacementMap& map, const MapMerit& merit) {
  const sim::MapPoint& best = map.points[map.best];
  std::vector<std::string> out;
  out.push_back("Optimum at " + where(best.position) + ": " + score_text(best.score) + " (success " +
                interval_text(best.success_ci, 100, 1) + " %), accelerometer-angle std " + fixed(best.noise.std_deg, 3) +
                " deg " + interval_text(best.noise.interval, 1, 3) +
                (best.noise.extrapolated ? ", an extrapolation (outside the measured positions)" : "") + ".");
  out.push_back("How sure: it ranks first in " + fixed(100 * map.probability_best, 1) + " % of " +
                std::to_string(map.options.resamples) + " paired bootstrap resamples of the runs; the best region (" +
                std::to_string(map.region.size()) + " of " + std::to_string(map.points.size()) +
                " points that the optimum does not outrank in " +
                fixed(100 * (1 - (1 - map.options.monte_carlo.confidence) / 2), 1) + " % of them) holds the first "
                "place in " + fixed(100 * map.region_probability, 1) + " %" +
                (map.region_extrapolated ? "; part of it lies outside the measured positions (extrapolated)" : "") +
                ". Ranked by " + merit.name + ".");
  if (const auto& g = map.gain) {
    std::string gain = "Against " + g->reference + " (the quietest measured placement unless --map-reference names "
                       "another), " + fixed(100 * g->distance_m, 1) + " cm away: " + g->reference + " " +
                       score_text(g->at_reference) + "; success rate " +
                       (g->success_difference >= 0 ? "+" : "") + fixed(100 * g->success_difference, 1) + " points " +
                       interval_text(g->success_difference_ci, 100, 1);
    if (g->rms_difference_deg)
      gain += ", RMS tilt " + fixed(*g->rms_difference_deg, 4) + " deg lower " +
              interval_text(g->rms_difference_ci, 1, 4) + " (runs up at both)";
    gain += ", time up " + (g->time_to_fall_difference_s >= 0 ? std::string("+") : std::string()) +
            fixed(g->time_to_fall_difference_s, 3) + " s " + interval_text(g->time_to_fall_difference_ci, 1, 3) +
            " (paired bootstrap, " + fixed(100 * map.options.monte_carlo.confidence, 0) + " %, each resample at one of " +
            std::to_string(g->field_levels) + " equal-probability levels of the field's noise at the optimum). The "
            "field puts the "
            "optimum's noise at " + fixed(std::exp(g->log_noise_ratio.value), 2) + " times " + g->reference +
            "'s position's (1-sigma factor " + fixed(std::exp(g->log_noise_ratio.sigma), 2) + "); at the top of its "
            "noise interval the optimum gives " + score_text(g->optimum_at_upper_noise) + ".";
    out.push_back(gain);
  }
  out.push_back(std::to_string(map.columns) + " x " + std::to_string(map.rows) + " grid, " +
                std::to_string(map.options.monte_carlo.runs) + " runs of " +
                fixed(map.options.monte_carlo.duration, 0) + " s per point (" + std::to_string(map.runs_simulated) +
                " runs, " + fixed(map.wall_seconds, 1) + " s wall); the Monte Carlo takes the field's median noise at "
                "each point as given.");
  return out;
}

Json map_json(const sim::PlacementMap& map, const sim::VibrationField& field) {
  Json points = Json::array();
  for (const auto& p : map.points)
    points.push_back({{"position_m", {p.position[0], p.position[1]}},
                      {"accel_angle_std_deg", p.noise.std_deg},
                      {"accel_angle_std_interval_deg", {p.noise.interval.lo, p.noise.interval.hi}},
                      {"extrapolated", p.noise.extrapolated},
                      {"runs", p.score.runs},
                      {"stayed_up", p.score.stayed_up},
                      {"success_ci", {p.success_ci.lo, p.success_ci.hi}},
                      {"rms_tilt_up_deg", p.score.rms_tilt_up_deg},
                      {"mean_time_to_fall_s", p.score.mean_time_to_fall}});
  Json measured = Json::array();
  for (const auto& m : map.measured)
    measured.push_back({{"name", m.placement.name},
                        {"position_m", {m.placement.position[0], m.placement.position[1]}},
                        {"accel_angle_std_deg", m.placement.std_deg},
                        {"stayed_up", m.score.stayed_up},
                        {"rms_tilt_up_deg", m.score.rms_tilt_up_deg},
                        {"mean_time_to_fall_s", m.score.mean_time_to_fall}});
  Json out{{"controller", {{"kind", sim::to_string(map.controller.kind)}, {"rate_hz", map.controller.rate_hz},
                           {"delay_samples", map.controller.delay_samples}}},
           {"grid", {{"columns", map.columns}, {"rows", map.rows}}},
           {"runs_per_point", map.options.monte_carlo.runs},
           {"duration_s", map.options.monte_carlo.duration},
           {"field", {{"method", "Gaussian-process regression of log std (universal kriging, REML)"},
                      {"length_scale_m", field.length_scale()},
                      {"signal_sd_log", field.signal_sd()},
                      {"mean_std_deg", field.mean_std_deg()}}},
           {"best", map.best},
           {"best_position_m", {map.points[map.best].position[0], map.points[map.best].position[1]}},
           {"probability_best", map.probability_best},
           {"region", map.region},
           {"region_probability", map.region_probability},
           {"region_extrapolated", map.region_extrapolated},
           {"resamples", map.options.resamples},
           {"wall_seconds", map.wall_seconds},
           {"points", points},
           {"measured", measured}};
  if (const auto& g = map.gain) {
    Json gain{{"reference", g->reference},
              {"distance_m", g->distance_m},
              {"success_difference", g->success_difference},
              {"success_difference_ci", {g->success_difference_ci.lo, g->success_difference_ci.hi}},
              {"time_up_difference_s", g->time_to_fall_difference_s},
              {"time_up_difference_ci", {g->time_to_fall_difference_ci.lo, g->time_to_fall_difference_ci.hi}},
              {"noise_ratio", std::exp(g->log_noise_ratio.value)},
              {"noise_ratio_log_sigma", g->log_noise_ratio.sigma},
              {"optimum_at_upper_noise_stayed_up", g->optimum_at_upper_noise.stayed_up},
              {"field_levels", g->field_levels}};
    gain["rms_difference_deg"] = g->rms_difference_deg ? Json(*g->rms_difference_deg) : Json();
    gain["rms_difference_ci"] = g->rms_difference_deg ? Json::array({g->rms_difference_ci.lo, g->rms_difference_ci.hi})
                                                      : Json();
    out["gain"] = gain;
  }
  return out;
}

}  // namespace

void add_map_section(Document& document, const sim::PlacementMap& map, const sim::VibrationField& field,
                     const std::string& key) {
  const MapMerit merit = map_merit(map);
  Section section{"placement-map" + key,
                  "Where to put the IMU: " + sim::to_string(map.controller.kind) + " controller at " +
                      fixed(map.controller.rate_hz, 0) + " Hz",
                  {}};
  section.blocks.push_back(Bullets{answer(map, merit)});
  section.blocks.push_back(FigureBlock{
      "placement-map" + key,
      "Top: the predicted " + merit.name + " at each grid point (five classes), the best region (crosses) and the "
      "optimum (star); bottom: the vibration field's accelerometer-angle std. Both with the cross-section, the hull of "
      "the measured positions (dashed; outside it the field is extrapolated) and the measured placements.",
      placement_map_figure(map, field)});
  section.blocks.push_back(field_text(field));
  document.insert_section(section);
  std::string results_key = "placement_map" + key;
  std::replace(results_key.begin(), results_key.end(), '-', '_');
  document.results[results_key] = map_json(map, field);
}

}  // namespace imutk::report
