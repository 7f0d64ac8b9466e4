#pragma once
// Figures through PLplot (svg driver for SVG, cairo drivers for PNG and PDF). A Figure is a plain value:
// build it, then render it to a string or save it to a file whose extension picks the format.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace imutk::figure {

enum class Style { line, dashed, dotted, points, line_points };

struct Series {
  std::string label;             // legend text; empty: not in the legend
  std::vector<double> x, y;
  std::vector<double> y_lo, y_hi;  // optional vertical error bars (same size as y when present)
  Style style = Style::line;
  int color = -1;                // index into the palette; -1 picks the next one
  int marker = -1;               // index into the marker shapes (circle, square, triangle, ...); -1: the colour's
};

struct Range {
  double min = 0.0;
  double max = 0.0;
};

// Where the legend goes. outside_right (the default) shrinks the plot area so the legend sits beside it and can
// never cover data; the inside positions are for callers that have measured an empty corner.
enum class LegendPosition { outside_right, top_right, top_left, bottom_right, bottom_left };

// The colour of the legend's bounding box (#4D4D4D), used for nothing else, so tests and tools can find the box.
inline constexpr int kLegendBoxRgb[3] = {77, 77, 77};

struct Panel {
  std::string title;
  std::string x_label, y_label;
  bool log_x = false, log_y = false;
  std::optional<Range> x_range, y_range;  // default: from the data (with a margin)
  std::vector<Series> series;
  bool legend = true;
  LegendPosition legend_position = LegendPosition::outside_right;
  // Lines of text written beside the plot (below the legend, right of the plot area), never over the data:
  // e.g. the fitted noise values of an Allan deviation plot.
  std::vector<std::string> notes;
  // When set, the x axis is categorical: label i is written at x = i instead of numeric tick labels.
  std::vector<std::string> x_categories;
};

// One or more panels on one page, in a grid of `columns` columns (filled row by row).
struct Figure {
  std::vector<Panel> panels;
  int width_px = 900;
  int height_px = 600;  // per row of panels
  int columns = 1;
};

enum class Format { svg, png, pdf };

// Format from the extension (.svg, .png, .pdf); throws UsageError for anything else.
Format format_for(const std::filesystem::path& path);

// Renders to the bytes of an SVG/PNG/PDF document. Throws UsageError for an empty figure or
// mismatched series sizes, ComputationError when PLplot fails. Thread-safe (serialised inside).
std::string render(const Figure& figure, Format format);

// Renders and writes atomically; the format follows the file extension.
void save(const Figure& figure, const std::filesystem::path& path);

}  // namespace imutk::figure
