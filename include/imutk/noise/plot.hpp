#pragma once
// Figures of a noise analysis (figure/figure.hpp values; render or save them with figure::render / figure::save):
// log-log Allan deviation with its confidence bars, the fitted model, each fitted term's asymptote, and the slope
// method's read-off points, with units in the labels.
#include <string>
#include <vector>

#include "imutk/allan/deviation.hpp"
#include "imutk/figure/figure.hpp"
#include "imutk/noise/analysis.hpp"

namespace imutk::noise {

struct PlotOptions {
  bool one_panel_per_channel = true;  // false: every channel on one panel (data and fit only, no asymptotes)
  bool asymptotes = true;
  bool slope_points = true;
  int curve_points = 200;             // samples of the fitted curve and asymptotes over the data's tau range
};

// curves[i] and analyses[i] belong to the same channel. With one panel per channel, a channel whose analysis has a
// spectrum gets its PSD panel (spectrum_panel) beside its Allan panel, two columns a row. Throws UsageError when the sizes differ or are zero.
[[nodiscard]] figure::Figure noise_figure(const std::vector<allan::AllanCurve>& curves,
                                          const std::vector<ChannelNoise>& analyses, const PlotOptions& options = {});

// The channel's Welch PSD in bands with their confidence band, its lines marked and listed beside the plot.
[[nodiscard]] figure::Panel spectrum_panel(const Spectrum& spectrum, const std::string& channel);

}  // namespace imutk::noise
