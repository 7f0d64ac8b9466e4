#pragma once
// Checks, from an SVG's geometry, that no legend box covers a data mark: for each legend box (the polyline drawn
// in figure::kLegendBoxRgb), every coloured data element drawn before it in the same panel (polylines of lines and
// error bars, sampled along each segment, and marker glyphs at their anchor) must lie outside the box.
#include <string>
#include <vector>

namespace imutk::test {

struct LegendCheck {
  int legends = 0;                     // legend boxes found
  int data_elements = 0;               // coloured data elements checked
  std::vector<std::string> overlaps;   // one line per data element inside a legend box
};

LegendCheck check_legends(const std::string& svg);

}  // namespace imutk::test
