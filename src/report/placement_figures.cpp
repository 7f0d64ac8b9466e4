#include "placement_figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
