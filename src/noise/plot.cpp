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

// The model with only one of its terms.
NoiseModel only(const NoiseModel& model, Term term) {
  NoiseModel one;
  one.units = model.units;
  switch (term) {
    case Term::Q: one.Q = model.Q; break;
    case Term::N:
      one.N = model.N;
      one.low_pass = model.low_pass;
      break;
    case Term::B: one.B = model.B; break;
    case Term::K: one.K = model.K; break;
    case Term::R: one.R = model.R; break;
    case Term::GM: one.gauss_markov = model.gauss_markov; break;
    case Term::GM2: one.gauss_markov2 = model.gauss_markov2; break;
    case Term::LP: break;  // drawn with N
  }
  return one;
}

const std::optional<Estimate>* only_estimate_slot(const NoiseModel& model, Term term) {
  switch (term) {
    case Term::Q: return &model.Q;
    case Term::N: return &model.N;
    case Term::B: return &model.B;
    case Term::K: return &model.K;
    case Term::R: return &model.R;
    case Term::GM:
    case Term::GM2:
    case Term::LP: break;
  }
  return nullptr;
}

bool has(const NoiseModel& model, Term term) {
  switch (term) {
    case Term::Q: return model.Q.has_value();
    case Term::N: return model.N.has_value();
    case Term::B: return model.B.has_value();
    case Term::K: return model.K.has_value();
    case Term::R: return model.R.has_value();
    case Term::GM: return model.gauss_markov.has_value();
    case Term::GM2: return model.gauss_markov2.has_value();
    case Term::LP: return false;  // drawn with N
  }
  return false;
}

std::string term_label(Term term) {
  switch (term) {
    case Term::Q: return "Q (quantization, -1)";
    case Term::N: return "N (white, -1/2; low-passed with LP)";
    case Term::B: return "B (bias instability, 0)";
    case Term::K: return "K (rate random walk, +1/2)";
    case Term::R: return "R (ramp, +1)";
    case Term::GM: return "Gauss-Markov";
    case Term::GM2: return "Gauss-Markov 2";
    case Term::LP: return "";
  }
  return "";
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
    for (Term term : all_terms) {
      const std::optional<Estimate>* slot = only_estimate_slot(noise.fit.model, term);
      if (slot == nullptr || !slot->has_value()) continue;  // GM, GM2 and LP are written below or with N
      const Estimate& e = **slot;
      panel.notes.push_back(prefix + std::string(to_string(term)) + " = " + format_number(e.value, digits::measured) +
                            (e.sigma > 0.0 ? " \u00b1 " + format_number(e.sigma, digits::label) : std::string()) + " " +
                            (curve.units.empty() ? "(units not given)" : native_units(term, curve.units)));
    }
    for (const auto& [name, process] : {std::pair{"GM", &noise.fit.model.gauss_markov},
                                        std::pair{"GM2", &noise.fit.model.gauss_markov2}})
      if (*process)
        panel.notes.push_back(
            prefix + name + " sigma = " + format_number((*process)->sigma.value, digits::measured) + " " + curve.units +
            ", tau_c = " + format_number((*process)->correlation_time.value, digits::measured) + " s");
    for (const Sinusoid& line : noise.fit.model.sinusoids)
      panel.notes.push_back(prefix + "SIN " + format_number(line.frequency, digits::measured) + " Hz = " +
                            format_number(line.amplitude.value, digits::measured) +
                            (line.amplitude.sigma > 0.0 ? " \u00b1 " + format_number(line.amplitude.sigma, digits::label)
                                                        : std::string()) +
                            " " + curve.units);
    panel.series.push_back(model_series(noise.fit.model, taus, fit_label, figure::Style::line, base));
    if (options.one_panel_per_channel && options.asymptotes) {
      int color = 1;
      for (Term term : all_terms) {
        if (!has(noise.fit.model, term)) continue;
        const figure::Series clipped = clipped_to_data(
            model_series(only(noise.fit.model, term), taus, term_label(term), figure::Style::dashed, ++color), curve);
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
