#include <cmath>

#include "imutk/core/number_format.hpp"
#include "imutk/noise/plot.hpp"

namespace imutk::noise {

figure::Panel spectrum_panel(const Spectrum& spectrum, const std::string& channel) {
  figure::Panel panel;
  panel.title = channel + ": Welch PSD (" + std::to_string(spectrum.segments) + " segments of " +
                std::to_string(spectrum.segment) + ")";
  panel.x_label = "frequency [Hz]";
  panel.y_label = "PSD [" + spectrum.units + "]";
  panel.log_x = panel.log_y = true;
  figure::Series bands;
  bands.label = "PSD, " + format_number(100.0 * spectrum.confidence, digits::label) + " % band";
  bands.style = figure::Style::line_points;
  bands.color = 0;
  for (const Spectrum::Band& b : spectrum.view) {
    if (!(b.psd > 0.0)) continue;
    bands.x.push_back(b.frequency);
    bands.y.push_back(b.psd);
    bands.y_lo.push_back(b.lo);
    bands.y_hi.push_back(b.hi);
  }
  if (bands.x.empty()) {
    panel.notes.push_back("no power above 0 Hz");
    return panel;
  }
  panel.series.push_back(bands);
  figure::Series lines;
  lines.label = "lines (false alarm " + format_number(100.0 * spectrum.false_alarm, digits::label) + " %)";
  lines.style = figure::Style::points;
  lines.color = 3;
  for (const SpectralLine& line : spectrum.lines) {
    // At its frequency, the line's power spread over one bin: where its peak stands in the full-resolution PSD.
    lines.x.push_back(line.frequency);
    lines.y.push_back(line.power / spectrum.resolution_hz);
    panel.notes.push_back(format_number(line.frequency, digits::measured) + " Hz: amplitude " +
                          format_number(line.amplitude, digits::measured) + ", " +
                          format_number(line.ratio, digits::label) + "x floor");
  }
  if (!lines.x.empty()) panel.series.push_back(lines);
  if (spectrum.lines.empty()) panel.notes.push_back("no lines");
  return panel;
}

}  // namespace imutk::noise
