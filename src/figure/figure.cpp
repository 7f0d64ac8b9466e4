#include "imutk/figure/figure.hpp"

#include <plplot/plplot.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"

namespace imutk::figure {
namespace {

// PLplot keeps global state, so every rendering holds this lock.
std::mutex plplot_mutex;
std::string plplot_abort_message;

void record_abort(PLCHAR_VECTOR message) { plplot_abort_message = message != nullptr ? message : "unknown"; }

// A colour-blind-safe palette (Okabe and Ito, 2008), cycled.
constexpr std::array<std::array<int, 3>, 8> palette{{{0, 114, 178},
                                                     {213, 94, 0},
                                                     {0, 158, 115},
                                                     {204, 121, 167},
                                                     {230, 159, 0},
                                                     {86, 180, 233},
                                                     {120, 120, 120},
                                                     {240, 228, 66}}};
constexpr int first_series_colour = 2;  // cmap0 index 0 is the background, 1 the axes
constexpr int legend_box_colour = 14;
// Marker shapes, distinguishable in print without colour (UTF-8 geometric shapes, which the SVG and cairo drivers
// draw from the font).
constexpr std::array<const char*, 8> markers{"\u25cf", "\u25a0", "\u25b2", "\u25c6", "\u25bc", "\u271a", "\u2716",
                                             "\u2605"};

const char* driver_for(Format format) {
  switch (format) {
    case Format::svg: return "svg";
    case Format::png: return "pngcairo";
    case Format::pdf: return "pdfcairo";
  }
  return "svg";
}

// PLplot treats '#' as its text escape; a literal '#' is written twice.
std::string escape_text(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    escaped += c;
    if (c == '#') escaped += '#';
  }
  return escaped;
}

void validate(const Figure& figure) {
  if (figure.panels.empty()) throw UsageError("figure has no panels");
  if (figure.width_px < 100 || figure.height_px < 100) throw UsageError("figure is smaller than 100 x 100 pixels");
  for (const auto& panel : figure.panels) {
    for (const auto& series : panel.series) {
      if (series.x.size() != series.y.size())
        throw UsageError("series '" + series.label + "' has " + std::to_string(series.x.size()) + " x values but " +
                         std::to_string(series.y.size()) + " y values");
      const bool has_bars = !series.y_lo.empty() || !series.y_hi.empty();
      if (has_bars && (series.y_lo.size() != series.y.size() || series.y_hi.size() != series.y.size()))
        throw UsageError("series '" + series.label + "' has error bars of a different length than its values");
    }
  }
}

// Data as PLplot coordinates: log10 on log axes; points that cannot be shown (non-finite, or <= 0 on a log axis)
// are left out.
struct Mapped {
  std::vector<PLFLT> x, y, lo, hi;
};

bool representable(double value, bool log) { return std::isfinite(value) && (!log || value > 0.0); }

Mapped map_series(const Series& series, const Panel& panel) {
  Mapped mapped;
  const bool bars = !series.y_lo.empty();
  auto axis = [](double v, bool log) { return log ? std::log10(v) : v; };
  for (std::size_t i = 0; i < series.x.size(); ++i) {
    if (!representable(series.x[i], panel.log_x) || !representable(series.y[i], panel.log_y)) continue;
    mapped.x.push_back(axis(series.x[i], panel.log_x));
    mapped.y.push_back(axis(series.y[i], panel.log_y));
    if (bars) {
      const double lo = representable(series.y_lo[i], panel.log_y) ? series.y_lo[i] : series.y[i];
      const double hi = representable(series.y_hi[i], panel.log_y) ? series.y_hi[i] : series.y[i];
      mapped.lo.push_back(axis(lo, panel.log_y));
      mapped.hi.push_back(axis(hi, panel.log_y));
    }
  }
  return mapped;
}

Range padded(double lo, double hi, bool log) {
  if (!(lo < hi)) {
    const double half = lo == 0.0 ? 1.0 : std::abs(lo) * 0.1;
    return {lo - half, hi + half};
  }
  const double margin = (hi - lo) * (log ? 0.02 : 0.05);
  return {lo - margin, hi + margin};
}

Range data_range(const std::vector<Mapped>& all, bool x_axis, bool log) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const auto& mapped : all) {
    const auto& values = x_axis ? mapped.x : mapped.y;
    for (double v : values) lo = std::min(lo, v), hi = std::max(hi, v);
    if (!x_axis)
      for (std::size_t i = 0; i < mapped.lo.size(); ++i)
        lo = std::min(lo, mapped.lo[i]), hi = std::max(hi, mapped.hi[i]);
  }
  if (!std::isfinite(lo)) return {0.0, 1.0};
  return padded(lo, hi, log);
}

Range given_range(const Range& range, bool log) {
  if (log && (range.min <= 0.0 || range.max <= 0.0)) throw UsageError("a log axis needs a positive range");
  if (!(range.min < range.max)) throw UsageError("axis range minimum must be below its maximum");
  return log ? Range{std::log10(range.min), std::log10(range.max)} : range;
}

PLINT line_style_for(Style style) {
  switch (style) {
    case Style::dashed: return 3;
    case Style::dotted: return 2;
    default: return 1;
  }
}

PLINT legend_placement(LegendPosition position) {
  switch (position) {
    case LegendPosition::outside_right: return PL_POSITION_RIGHT | PL_POSITION_OUTSIDE;  // centred beside the plot
    case LegendPosition::top_left: return PL_POSITION_TOP | PL_POSITION_LEFT | PL_POSITION_INSIDE;
    case LegendPosition::bottom_right: return PL_POSITION_BOTTOM | PL_POSITION_RIGHT | PL_POSITION_INSIDE;
    case LegendPosition::bottom_left: return PL_POSITION_BOTTOM | PL_POSITION_LEFT | PL_POSITION_INSIDE;
    case LegendPosition::top_right: break;
  }
  return PL_POSITION_TOP | PL_POSITION_RIGHT | PL_POSITION_INSIDE;
}

// A label's width in "average characters": each ASCII character weighted by its advance in DejaVu Sans (the widest
// of the common sans-serif fonts a browser or cairo falls back to; units per em 2048) over the mean advance of
// lowercase text with spaces (1065), so that ordinary labels measure as before and capitals, 'm' and 'w' wider.
// Other characters (degree signs, Greek) count as an 'M'.
double text_width(const std::string& text) {
  static constexpr std::array<short, 95> advance{
      651,  823,  942,  1716, 1303, 1946, 1597, 563,  799,  799,  1024, 1716, 651,  739,  651,  690,   // ' '..'/'
      1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 690,  690,  1716, 1716, 1716, 1087,  // '0'..'?'
      2048, 1401, 1405, 1430, 1577, 1294, 1178, 1587, 1540, 604,  604,  1343, 1141, 1767, 1532, 1612,  // '@'..'O'
      1235, 1612, 1423, 1300, 1251, 1499, 1401, 2025, 1403, 1251, 1403, 799,  690,  799,  1716, 1024,  // 'P'..'_'
      1024, 1255, 1300, 1126, 1300, 1260, 721,  1300, 1298, 569,  569,  1186, 569,  1995, 1298, 1253,  // '`'..'o'
      1300, 1300, 842,  1067, 803,  1298, 1212, 1675, 1212, 1212, 1075, 1303, 690,  1303, 1716};       // 'p'..'~'
  double width = 0.0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if ((c & 0xC0) == 0x80) continue;  // a UTF-8 continuation byte
    width += (c >= 32 && c < 127 ? advance[c - 32] : 1767) / 1065.0;
  }
  return width;
}

const char* marker_for(const Series& series, int colour_index) {
  const int index = series.marker >= 0 ? series.marker : colour_index;
  return markers[static_cast<std::size_t>(index) % markers.size()];
}

bool draws_line(Style style) { return style != Style::points; }
bool draws_points(Style style) { return style == Style::points || style == Style::line_points; }

// One function: the PLplot calls for a panel in the order PLplot needs them (viewport, axes, series, legend).
void draw_panel(const Panel& panel) {
  std::vector<Mapped> mapped;
  mapped.reserve(panel.series.size());
  for (const auto& series : panel.series) mapped.push_back(map_series(series, panel));
  const Range xr = panel.x_range ? given_range(*panel.x_range, panel.log_x) : data_range(mapped, true, panel.log_x);
  const Range yr = panel.y_range ? given_range(*panel.y_range, panel.log_y) : data_range(mapped, false, panel.log_y);

  pladv(0);
  // Room for an outside legend: the longest label at the legend's character size (this PLplot has no plstrl, so
  // 0.72 of the character height per average character, text_width's), the sample line (plot_width
  // below, a fraction of the plot's width) and the text offset and box margins.
  double right = 0.95;
  if ((panel.legend && panel.legend_position == LegendPosition::outside_right) || !panel.notes.empty()) {
    plschr(0.0, 0.7);
    PLFLT default_height = 0.0, char_mm = 0.0;
    plgchr(&default_height, &char_mm);
    double longest = 0.0;
    for (const auto& series : panel.series)
      if (panel.legend) longest = std::max(longest, text_width(series.label));
    for (const auto& note : panel.notes) longest = std::max(longest, text_width(note));
    const double longest_mm = 0.72 * char_mm * longest;
    plschr(0.0, 0.8);
    if (longest_mm > 0.0) {
      PLFLT x_min = 0, x_max = 0, y_min = 0, y_max = 0;
      plgspa(&x_min, &x_max, &y_min, &y_max);  // subpage in mm
      const double width_mm = std::max(1.0, x_max - x_min);
      const double fixed_mm = longest_mm + 7.0 * char_mm;
      // right = 0.99 - (fixed + 0.04 (right - 0.1) width) / width, solved for right.
      right = std::max(0.4, (0.99 - fixed_mm / width_mm + 0.004) / 1.04);
    }
  }
  plvpor(0.1, right, 0.15, 0.9);
  plwind(xr.min, xr.max, yr.min, yr.max);
  plcol0(1);
  plwidth(1.0);
  pllsty(1);
  // The grid pass draws grid lines only; the axis pass draws ticks and labels on top of it.
  const std::string x_options = std::string(panel.log_x ? "l" : "") + "g";
  const std::string y_options = std::string(panel.log_y ? "l" : "") + "g";
  plschr(0.0, 0.8);
  plcol0(15);  // light grid first, then axes on top
  plbox(x_options.c_str(), 0.0, 0, y_options.c_str(), 0.0, 0);
  plcol0(1);
  const bool categorical = !panel.x_categories.empty();
  plbox(categorical ? "bc" : (panel.log_x ? "bcnstl" : "bcnst"), 0.0, 0, panel.log_y ? "bcnstvl" : "bcnstv", 0.0, 0);
  for (std::size_t i = 0; i < panel.x_categories.size(); ++i) {
    const double position = (static_cast<double>(i) - xr.min) / (xr.max - xr.min);
    if (position >= 0.0 && position <= 1.0) plmtex("b", 1.5, position, 0.5, escape_text(panel.x_categories[i]).c_str());
  }
  pllab(escape_text(panel.x_label).c_str(), escape_text(panel.y_label).c_str(), escape_text(panel.title).c_str());

  std::vector<PLINT> legend_options, colours, styles, symbol_numbers;
  std::vector<PLFLT> widths, symbol_scales;
  std::vector<std::string> labels;
  std::vector<const char*> symbols;
  int next_colour = 0;
  for (std::size_t s = 0; s < panel.series.size(); ++s) {
    const auto& series = panel.series[s];
    const auto& data = mapped[s];
    const int colour_index = series.color >= 0 ? series.color : next_colour++;
    const PLINT colour = first_series_colour + colour_index % static_cast<int>(palette.size());
    plcol0(colour);
    plwidth(1.5);
    const auto n = static_cast<PLINT>(data.x.size());
    if (n > 0) {
      if (!data.lo.empty()) {
        pllsty(1);
        plerry(n, data.x.data(), data.lo.data(), data.hi.data());
      }
      if (draws_line(series.style) && n > 1) {
        pllsty(line_style_for(series.style));
        plline(n, data.x.data(), data.y.data());
      }
      if (draws_points(series.style)) plstring(n, data.x.data(), data.y.data(), marker_for(series, colour_index));
    }
    pllsty(1);
    if (panel.legend && !series.label.empty()) {
      PLINT option = 0;
      if (draws_line(series.style)) option |= PL_LEGEND_LINE;
      if (draws_points(series.style)) option |= PL_LEGEND_SYMBOL;
      legend_options.push_back(option);
      colours.push_back(colour);
      styles.push_back(line_style_for(series.style));
      widths.push_back(1.5);
      symbol_scales.push_back(1.0);
      symbol_numbers.push_back(1);
      symbols.push_back(marker_for(series, colour_index));
      labels.push_back(escape_text(series.label));
    }
  }
  // Notes in the right margin from the bottom of the plot area up, at the legend's size.
  plschr(0.0, 0.7);
  plcol0(1);
  for (std::size_t k = 0; k < panel.notes.size(); ++k) {
    const double from_bottom = 0.02 + 0.065 * static_cast<double>(panel.notes.size() - 1 - k);
    plmtex("rv", 1.0, from_bottom, 0.0, escape_text(panel.notes[k]).c_str());
  }
  plschr(0.0, 0.8);
  if (!labels.empty()) {
    std::vector<const char*> texts;
    for (const auto& label : labels) texts.push_back(label.c_str());
    const auto count = static_cast<PLINT>(labels.size());
    std::vector<PLINT> text_colours(labels.size(), 1);
    PLFLT legend_width = 0, legend_height = 0;
    plschr(0.0, 0.7);
    pllegend(&legend_width, &legend_height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, legend_placement(panel.legend_position),
             0.01, 0.0, 0.04, 0, legend_box_colour, 1, 0, 0, count, legend_options.data(), 1.0, 0.8, 2.2, 0.0,
             text_colours.data(), texts.data(), nullptr, nullptr, nullptr, nullptr, colours.data(), styles.data(),
             widths.data(), colours.data(), symbol_scales.data(), symbol_numbers.data(), symbols.data());
    plschr(0.0, 0.8);
  }
}

std::string render_locked(const Figure& figure, Format format) {
  char temporary[] = "/tmp/imutk-figure-XXXXXX";
  const int fd = ::mkstemp(temporary);
  if (fd < 0) throw IoError("cannot create a temporary file for a figure");
  ::close(fd);
  struct Remove {
    const char* path;
    ~Remove() { std::remove(path); }
  } remove_temporary{temporary};

  plplot_abort_message.clear();
  plsabort(record_abort);
  PLINT stream = 0;
  plmkstrm(&stream);
  if (stream < 0) throw ComputationError("PLplot could not create a plot stream");
  plsdev(driver_for(format));
  plsfnam(temporary);
  const auto panels = static_cast<PLINT>(figure.panels.size());
  const PLINT columns = std::max(1, std::min(figure.columns, static_cast<int>(panels)));
  const PLINT rows = (panels + columns - 1) / columns;
  plspage(90.0, 90.0, figure.width_px, figure.height_px * rows, 0, 0);
  plscolbg(255, 255, 255);
  plscol0a(1, 0, 0, 0, 1.0);
  plscol0a(15, 225, 225, 225, 1.0);
  plscol0a(legend_box_colour, kLegendBoxRgb[0], kLegendBoxRgb[1], kLegendBoxRgb[2], 1.0);
  for (std::size_t i = 0; i < palette.size(); ++i)
    plscol0a(first_series_colour + static_cast<PLINT>(i), palette[i][0], palette[i][1], palette[i][2], 1.0);
  plsetopt("verbose", "0");
  plssub(columns, rows);
  plinit();
  for (const auto& panel : figure.panels) draw_panel(panel);
  plend1();
  if (!plplot_abort_message.empty()) throw ComputationError("PLplot: " + plplot_abort_message);
  std::string bytes = read_file(temporary);
  if (bytes.empty()) throw ComputationError(std::string("PLplot's ") + driver_for(format) + " driver wrote nothing");
  return bytes;
}

}  // namespace

Format format_for(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  if (extension == ".svg") return Format::svg;
  if (extension == ".png") return Format::png;
  if (extension == ".pdf") return Format::pdf;
  throw UsageError("cannot plot to '" + path.string() + "': the extension must be .svg, .png or .pdf");
}

std::string render(const Figure& figure, Format format) {
  validate(figure);
  std::lock_guard lock(plplot_mutex);
  return render_locked(figure, format);
}

void save(const Figure& figure, const std::filesystem::path& path) {
  write_file_atomically(path, render(figure, format_for(path)));
}

}  // namespace imutk::figure
