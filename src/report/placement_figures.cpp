#include "placement_figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "imutk/core/number_format.hpp"

namespace imutk::report {
namespace {

std::string axis_label(const std::string& quantity, const std::string& units) {
  return quantity + " [" + (units.empty() ? "units not given" : units) + "]";
}

std::string percent(double confidence) { return std::to_string(static_cast<int>(std::lround(confidence * 100))) + " %"; }

}  // namespace

std::size_t time_series_stride(std::size_t samples) { return (samples + kMaxTimeSeriesPoints - 1) / kMaxTimeSeriesPoints; }

figure::Figure time_series_figure(const stats::PlacementSet& set, const stats::PlacementStats& stats) {
  figure::Figure fig;
  // A grid of small multiples: two columns from four groups on, so the page stays about as tall as it is wide.
  fig.columns = set.groups.size() >= 4 ? 2 : 1;
  fig.width_px = fig.columns == 1 ? 900 : 1100;
  fig.height_px = 240;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, t_max = 0.0;
  for (const auto& group : set.groups) {
    const auto& r = group.recordings.front();
    const auto [min, max] = std::minmax_element(r.values.begin(), r.values.end());
    lo = std::min(lo, *min);
    hi = std::max(hi, *max);
    t_max = std::max(t_max, static_cast<double>(r.values.size()) / r.rate_hz);
  }
  const double margin = hi > lo ? 0.05 * (hi - lo) : 1.0;
  const std::size_t rows = (set.groups.size() + static_cast<std::size_t>(fig.columns) - 1) / static_cast<std::size_t>(fig.columns);
  for (std::size_t g = 0; g < set.groups.size(); ++g) {
    const auto& group = set.groups[g];
    const auto& r = group.recordings.front();
    figure::Series series;
    series.label = r.source;
    const std::size_t stride = time_series_stride(r.values.size());
    for (std::size_t i = 0; i < r.values.size(); i += stride) {
      series.x.push_back(r.time_s.empty() ? static_cast<double>(i) / r.rate_hz : r.time_s[i]);
      series.y.push_back(r.values[i]);
    }
    series.color = static_cast<int>(g);
    figure::Panel panel;
    panel.title = group.name + ": " + r.source;
    panel.x_label = g / static_cast<std::size_t>(fig.columns) + 1 == rows ? "time [s]" : "";
    panel.y_label = axis_label(stats.signal_name, stats.units);
    panel.x_range = figure::Range{0.0, t_max};
    panel.y_range = figure::Range{lo - margin, hi + margin};
    panel.legend = false;  // the title names the recording
    panel.series.push_back(std::move(series));
    fig.panels.push_back(std::move(panel));
  }
  return fig;
}

figure::Figure spread_figure(const stats::PlacementStats& stats) {
  figure::Panel panel;
  panel.title = "Standard deviation per group";
  panel.x_label = "group";
  panel.y_label = axis_label("std of " + stats.signal_name, stats.units);
  for (const auto& group : stats.groups) panel.x_categories.push_back(group.name);
  panel.x_range = figure::Range{-0.5, static_cast<double>(stats.groups.size()) - 0.5};
  figure::Series recordings{"each recording", {}, {}, {}, {}, figure::Style::points, 0, 0};
  figure::Series pooled{"pooled std, " + percent(stats.confidence) + " bootstrap", {}, {}, {}, {},
                        figure::Style::points, 1, 1};
  figure::Series published{"published", {}, {}, {}, {}, figure::Style::points, 3, 3};
  double top = 0.0;
  for (std::size_t g = 0; g < stats.groups.size(); ++g) {
    const auto& group = stats.groups[g];
    const double x = static_cast<double>(g);
    const auto count = static_cast<double>(group.recordings.size());
    for (std::size_t r = 0; r < group.recordings.size(); ++r) {
      recordings.x.push_back(x - 0.3 + 0.2 * static_cast<double>(r) / std::max(1.0, count - 1.0));
      recordings.y.push_back(group.recordings[r].std);
      top = std::max(top, group.recordings[r].std);
    }
    pooled.x.push_back(x + 0.08);
    pooled.y.push_back(group.pooled.value);
    pooled.y_lo.push_back(group.pooled_std_bootstrap.lo);
    pooled.y_hi.push_back(group.pooled_std_bootstrap.hi);
    top = std::max(top, group.pooled_std_bootstrap.hi);
    if (group.published_std) {
      published.x.push_back(x + 0.25);
      published.y.push_back(group.published_std->published);
      top = std::max(top, group.published_std->published);
    }
  }
  panel.y_range = figure::Range{0.0, 1.08 * top};
  panel.series.push_back(std::move(recordings));
  panel.series.push_back(std::move(pooled));
  if (!published.x.empty()) panel.series.push_back(std::move(published));
  figure::Figure fig;
  fig.width_px = 1000;
  fig.height_px = 480;
  fig.panels.push_back(std::move(panel));
  return fig;
}

figure::Figure allan_figure(const stats::PlacementStats& stats) {
  figure::Panel panel;
  panel.title = "Overlapping Allan deviation per group";
  panel.x_label = "averaging time tau [s]";
  panel.y_label = axis_label("OADEV of " + stats.signal_name, stats.units);
  panel.log_x = panel.log_y = true;
  const auto groups = static_cast<double>(stats.groups.size());
  for (std::size_t g = 0; g < stats.groups.size(); ++g) {
    figure::Series series;
    series.label = stats.groups[g].name;
    series.style = figure::Style::line_points;
    series.color = static_cast<int>(g);
    series.marker = static_cast<int>(g);
    // Each group a few per cent apart in tau, so equal curves and their bars stay visible side by side.
    const double shift = std::pow(1.04, static_cast<double>(g) - (groups - 1.0) / 2.0);
    for (const auto& p : stats.groups[g].oadev)
      if (p.dev > 0.0) {
        series.x.push_back(p.tau * shift);
        series.y.push_back(p.dev);
        series.y_lo.push_back(p.lo > 0.0 ? p.lo : p.dev);
        series.y_hi.push_back(p.hi > 0.0 ? p.hi : p.dev);
      }
    if (!series.x.empty()) panel.series.push_back(std::move(series));
  }
  figure::Figure fig;
  fig.width_px = 1000;
  fig.height_px = 540;
  fig.panels.push_back(std::move(panel));
  return fig;
}

}  // namespace imutk::report

namespace imutk::report {

MapMerit map_merit(const sim::PlacementMap& map) {
  MapMerit m;
  bool differ = false;
  for (const auto& p : map.points) differ = differ || p.score.stayed_up != map.points.front().score.stayed_up;
  const bool all_up = !differ && map.points.front().score.stayed_up == map.points.front().score.runs;
  const bool none_up = !differ && map.points.front().score.stayed_up == 0;
  for (const auto& p : map.points) {
    const double share = static_cast<double>(p.score.stayed_up) / static_cast<double>(p.score.runs);
    m.values.push_back(all_up ? -p.score.rms_tilt_up_deg : none_up ? p.score.mean_time_to_fall : 100.0 * share);
  }
  m.name = all_up ? "RMS tilt" : none_up ? "mean time to fall" : "runs up";
  m.units = all_up ? "deg" : none_up ? "s" : "%";
  m.lower_is_better = all_up;
  return m;
}

namespace {

constexpr int kClasses = 5;

// The grid points in kClasses equal-width classes of `values` (higher better first), one square series each.
void add_classes(figure::Panel& panel, const sim::PlacementMap& map, const std::vector<double>& values, bool negate,
                 const std::string& units, int decimals) {
  const auto [lo_it, hi_it] = std::minmax_element(values.begin(), values.end());
  const double lo = *lo_it, hi = *hi_it, width = hi > lo ? (hi - lo) / kClasses : 1.0;
  for (int c = kClasses - 1; c >= 0; --c) {
    figure::Series s;
    s.style = figure::Style::points;
    s.marker = 1;
    s.color = kClasses - 1 - c;
    for (std::size_t p = 0; p < map.points.size(); ++p) {
      const int k = std::min(kClasses - 1, static_cast<int>((values[p] - lo) / width));
      if (k != c) continue;
      s.x.push_back(map.points[p].position[0]);
      s.y.push_back(map.points[p].position[1]);
    }
    const double a = lo + c * width, b = hi > lo ? a + width : a;
    const double from = negate ? -b : a, to = negate ? -a : b;
    s.label = format_fixed(from, decimals) + " to " + format_fixed(to, decimals) + " " + units;
    if (!s.x.empty()) panel.series.push_back(std::move(s));
    if (hi <= lo) break;
  }
}

// Outline, hull, measured placements: the same on both panels.
void add_geometry(figure::Panel& panel, const sim::PlacementMap& map, const sim::VibrationField& field) {
  figure::Series outline;
  outline.label = "cross-section";
  outline.color = 6;
  for (const auto& [u, v] :
       {std::pair{0.0, 0.0}, std::pair{1.0, 0.0}, std::pair{1.0, 1.0}, std::pair{0.0, 1.0}, std::pair{0.0, 0.0}}) {
    const auto p = map.section.at(u, v);
    outline.x.push_back(p[0]);
    outline.y.push_back(p[1]);
  }
  panel.series.push_back(outline);
  figure::Series hull;
  hull.label = "hull of the measured";
  hull.style = figure::Style::dashed;
  hull.color = 6;
  for (const auto& p : field.hull()) {
    hull.x.push_back(p[0]);
    hull.y.push_back(p[1]);
  }
  hull.x.push_back(field.hull().front()[0]);
  hull.y.push_back(field.hull().front()[1]);
  panel.series.push_back(hull);
  int marker = 2;
  for (const auto& m : map.measured) {
    figure::Series s;
    s.label = m.placement.name + " (measured)";
    s.style = figure::Style::points;
    s.color = 6;
    s.marker = marker;
    marker = marker == 6 ? 2 : marker + 1;
    s.x = {m.placement.position[0]};
    s.y = {m.placement.position[1]};
    panel.series.push_back(std::move(s));
  }
}

}  // namespace

figure::Figure placement_map_figure(const sim::PlacementMap& map, const sim::VibrationField& field) {
  figure::Figure fig;
  fig.columns = 1;  // one above the other: each map keeps its legend beside it at the report's width
  fig.width_px = 1000;
  fig.height_px = 620;
  double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;
  for (const auto& [u, v] : {std::pair{0.0, 0.0}, std::pair{1.0, 0.0}, std::pair{1.0, 1.0}, std::pair{0.0, 1.0}}) {
    const auto p = map.section.at(u, v);
    x_lo = std::min(x_lo, p[0]);
    x_hi = std::max(x_hi, p[0]);
    y_lo = std::min(y_lo, p[1]);
    y_hi = std::max(y_hi, p[1]);
  }
  const double margin = 0.05 * std::max(x_hi - x_lo, y_hi - y_lo);
  const MapMerit merit = map_merit(map);
  figure::Panel balance;
  balance.title = "Predicted " + merit.name;
  balance.x_label = "x [m]";
  balance.y_label = "y [m] (up from the pivot)";
  balance.x_range = figure::Range{x_lo - margin, x_hi + margin};
  balance.y_range = figure::Range{y_lo - margin, y_hi + margin};
  add_classes(balance, map, merit.values, merit.lower_is_better, merit.units, merit.units == "%" ? 0 : 3);
  add_geometry(balance, map, field);
  figure::Series region;
  region.label = "best region";
  region.style = figure::Style::points;
  region.marker = 5;
  region.color = 6;
  for (const std::size_t p : map.region) {
    region.x.push_back(map.points[p].position[0]);
    region.y.push_back(map.points[p].position[1]);
  }
  balance.series.push_back(region);
  figure::Series best;
  best.label = "optimum";
  best.style = figure::Style::points;
  best.marker = 7;
  best.color = 7;
  best.x = {map.points[map.best].position[0]};
  best.y = {map.points[map.best].position[1]};
  balance.series.push_back(best);
  figure::Panel noise = balance;
  noise.title = "Accelerometer-angle std, vibration field";
  noise.series.clear();
  std::vector<double> stds;
  for (const auto& p : map.points) stds.push_back(-p.noise.std_deg);  // quieter is better: first class
  add_classes(noise, map, stds, true, "deg", 3);
  add_geometry(noise, map, field);
  fig.panels = {balance, noise};
  return fig;
}

}  // namespace imutk::report
