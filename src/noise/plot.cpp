#include "imutk/noise/plot.hpp"

#include <cmath>

#include "imutk/core/error.hpp"
#include "imutk/core/number_format.hpp"

namespace imutk::noise {
namespace {

std::vector<double> log_grid(double first, double last, int count) {
  std::vector<double> taus;
  for (int i = 0; i < count; ++i)
    taus.push_back(first * std::pow(last / first, count > 1 ? static_cast<double>(i) / (count - 1) : 0.0));
  return taus;
}

figure::Series data_series(const allan::AllanCurve& curve, const std::string& label, int color) {
  figure::Series s;
  s.label = label;
  s.style = figure::Style::points;
  s.color = color;
  bool bounds = !curve.points.empty();
  for (const allan::AllanPoint& p : curve.points) bounds = bounds && p.hi > p.lo && p.lo > 0.0;
  for (const allan::AllanPoint& p : curve.points) {
    if (!(p.dev > 0.0)) continue;
    s.x.push_back(p.tau);
    s.y.push_back(p.dev);
    if (bounds) {
      s.y_lo.push_back(p.lo);
      s.y_hi.push_back(p.hi);
    }
  }
  return s;
}

figure::Series model_series(const NoiseModel& model, const std::vector<double>& taus, const std::string& label,
                            figure::Style style, int color) {
  figure::Series s;
  s.label = label;
  s.style = style;
  s.color = color;
  for (double tau : taus) {
    const double variance = allan_variance(model, tau);
    if (variance > 0.0) {
      s.x.push_back(tau);
      s.y.push_back(std::sqrt(variance));
    }
  }
  return s;
}

// The model with only one of its terms, and the filter that shapes it (N with its LP).
NoiseModel only(const NoiseModel& model, Term term) {
  NoiseModel one;
  one.units = model.units;
  one.sample_interval = model.sample_interval;
  for (const auto& [t, parameters] : model.terms)
    if (t == term || info(t).shapes == term) one.terms[t] = parameters;
  return one;
}

// Keeps a term's curve to the plotted range of the data (a decade below its minimum) so it does not dominate.
figure::Series clipped_to_data(const figure::Series& s, const allan::AllanCurve& curve) {
  double floor = curve.points.front().dev;
  for (const auto& p : curve.points) floor = std::min(floor, p.dev > 0 ? p.dev : floor);
  figure::Series clipped = s;
  clipped.x.clear();
  clipped.y.clear();
  for (std::size_t i = 0; i < s.x.size(); ++i)
    if (s.y[i] >= floor / 10.0) {
      clipped.x.push_back(s.x[i]);
      clipped.y.push_back(s.y[i]);
    }
  return clipped;
}

std::string deviation_name(const allan::AllanCurve& curve) {
  std::string name = allan::to_string(curve.deviation);
  for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return name;
}

}  // namespace

// One function: the figure built panel by panel, series by series, in the order they are drawn.
figure::Figure noise_figure(const std::vector<allan::AllanCurve>& curves, const std::vector<ChannelNoise>& analyses,
                            const PlotOptions& options) {
  if (curves.empty() || curves.size() != analyses.size())
    throw UsageError("noise figure: need one analysis per curve (got " + std::to_string(curves.size()) + " curves, " +
                     std::to_string(analyses.size()) + " analyses)");
  figure::Figure fig;
  bool with_spectra = false;
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const allan::AllanCurve& curve = curves[c];
    const ChannelNoise& noise = analyses[c];
    if (curve.points.empty()) continue;
    if (options.one_panel_per_channel || fig.panels.empty()) {
      figure::Panel panel;
      panel.title = options.one_panel_per_channel ? curve.channel + ": " + deviation_name(curve) + " and IEEE 952 fit"
                                                  : deviation_name(curve) + " and IEEE 952 fits";
      panel.x_label = "averaging time tau [s]";
      panel.y_label = deviation_name(curve) + " [" + (curve.units.empty() ? "units not given" : curve.units) + "]";
      panel.log_x = panel.log_y = true;
      fig.panels.push_back(panel);
    }
    figure::Panel& panel = fig.panels.back();
    const int base = options.one_panel_per_channel ? 0 : static_cast<int>(c);
    // The fitted model is drawn over its fit range only.
    const double first = std::max(curve.points.front().tau, noise.tau_min.value_or(0.0));
    const double last = std::min(curve.points.back().tau, noise.tau_max.value_or(curve.points.back().tau));
    const std::vector<double> taus = log_grid(first, std::max(first, last), std::max(2, options.curve_points));
    const std::string prefix = options.one_panel_per_channel ? "" : curve.channel + " ";
    panel.series.push_back(data_series(curve, prefix + deviation_name(curve) + " (68 % bounds)", base));
    // The range the fit used: the limits given, else the curve's own ends.
    const std::string fit_label = prefix + "fit (" + format_number(first, digits::measured) + " to " +
                                  format_number(std::max(first, last), digits::measured) + " s)";
    // The fitted values, written beside the plot.
    // One-parameter terms with their sigma, then the terms of several parameters (a filter is drawn with its term).
    for (const auto& [term, parameters] : noise.fit.model.terms) {
      const TermInfo& entry = info(term);
      if (entry.role == FitRole::filter || parameters.size() != 1) continue;
      const Estimate& e = parameters[0];
      panel.notes.push_back(prefix + std::string(entry.name) + " = " + format_number(e.value, digits::measured) +
                            (e.limit != RangeLimit::none ? limit_note(e.limit)
                             : e.sigma > 0.0             ? " \u00b1 " + format_number(e.sigma, digits::label)
                                                         : std::string()) +
                            " " + (curve.units.empty() ? "(units not given)" : native_units(term, curve.units)));
    }
    for (const auto& [term, parameters] : noise.fit.model.terms) {
      const TermInfo& entry = info(term);
      if (entry.role == FitRole::filter || parameters.size() == 1) continue;
      std::string note = prefix + std::string(entry.name);
      for (std::size_t p = 0; p < parameters.size(); ++p)
        note += (p == 0 ? " " : ", ") + std::string(entry.parameters[p].label) + " = " +
                format_number(parameters[p].value, digits::measured) + " " + native_units(term, curve.units, p) +
                limit_note(parameters[p].limit);
      panel.notes.push_back(note);
    }
    for (const Sinusoid& line : noise.fit.model.sinusoids)
      panel.notes.push_back(prefix + "SIN " + format_number(line.frequency, digits::measured) + " Hz = " +
                            format_number(line.amplitude.value, digits::measured) +
                            (line.amplitude.sigma > 0.0 ? " \u00b1 " + format_number(line.amplitude.sigma, digits::label)
                                                        : std::string()) +
                            " " + curve.units);
    panel.series.push_back(model_series(noise.fit.model, taus, fit_label, figure::Style::line, base));
    if (options.one_panel_per_channel && options.asymptotes) {
      int color = 1;
      for (const auto& [term, parameters] : noise.fit.model.terms) {
        if (info(term).role == FitRole::filter) continue;  // drawn with the term it shapes
        const figure::Series clipped = clipped_to_data(
            model_series(only(noise.fit.model, term), taus, std::string(info(term).label), figure::Style::dashed,
                         ++color),
            curve);
        if (clipped.x.size() >= 2) panel.series.push_back(clipped);
      }
      for (const Sinusoid& line : noise.fit.model.sinusoids) {
        NoiseModel alone;
        alone.sinusoids = {line};
        const figure::Series clipped = clipped_to_data(
            model_series(alone, taus, "sinusoid " + format_number(line.frequency, digits::label) + " Hz",
                         figure::Style::dotted, ++color),
            curve);
        if (clipped.x.size() >= 2) panel.series.push_back(clipped);
      }
    }
    if (options.slope_points && !noise.slope.readings.empty()) {
      figure::Series s;
      s.label = prefix + "slope-method read-offs";
      s.style = figure::Style::points;
      s.color = options.one_panel_per_channel ? 1 : base;
      for (const SlopeReading& r : noise.slope.readings) {
        s.x.push_back(r.read_tau);
        s.y.push_back(r.read_dev);
      }
      panel.series.push_back(s);
    }
    if (options.one_panel_per_channel && noise.spectrum) {
      fig.panels.push_back(spectrum_panel(*noise.spectrum, curve.channel));
      with_spectra = true;
    }
  }
  if (fig.panels.empty()) throw UsageError("noise figure: the curves have no points");
  // Several channels: a grid of two columns, not a tall stack; wide enough for the legend and the fitted values.
  // With spectra, each row is one channel: its Allan panel, then its PSD.
  fig.columns = fig.panels.size() >= 3 || with_spectra ? 2 : 1;
  fig.width_px = fig.columns == 1 ? 1100 : 1900;
  fig.height_px = 560;
  return fig;
}

}  // namespace imutk::noise
