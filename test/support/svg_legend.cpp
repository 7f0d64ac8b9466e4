#include "svg_legend.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace imutk::test {
namespace {

// The value of attribute `name` in the element text, or "".
std::string attribute(const std::string& element, const std::string& name) {
  const std::string key = " " + name + "=\"";  // PLplot indents every attribute, so a space always precedes it
  auto at = element.find(key);
  if (at == std::string::npos) return "";
  at += key.size();
  return element.substr(at, element.find('"', at) - at);
}

struct Point {
  double x, y;
};

std::vector<Point> points_of(const std::string& list) {
  std::vector<Point> out;
  std::istringstream in(list);
  std::string pair;
  while (in >> pair) {
    Point p{};
    if (std::sscanf(pair.c_str(), "%lf,%lf", &p.x, &p.y) == 2) out.push_back(p);
  }
  return out;
}

bool neutral(const std::string& colour) {
  // Axes and text (black), the grid (light grey), the background (white) and the legend box itself.
  return colour.empty() || colour == "#000000" || colour == "#E1E1E1" || colour == "#FFFFFF" || colour == "#4D4D4D" ||
         colour == "none";
}

}  // namespace

LegendCheck check_legends(const std::string& svg) {
  LegendCheck result;
  struct Element {
    std::vector<Point> points;
    std::string description;
  };
  std::vector<Element> pending;  // data elements since the last legend box
  std::size_t at = 0;
  while (true) {
    const auto polyline = svg.find("<polyline", at);
    const auto text = svg.find("<text", at);
    const auto next = std::min(polyline, text);
    if (next == std::string::npos) break;
    const auto end = svg.find('>', next);
    const std::string element = svg.substr(next, end - next);
    at = end;
    if (next == polyline) {
      const std::string stroke = attribute(element, "stroke");
      const auto points = points_of(attribute(element, "points"));
      if (stroke == "#4D4D4D") {
        ++result.legends;
        double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
        for (const auto& p : points) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
        for (const auto& e : pending) {
          ++result.data_elements;
          for (const auto& p : e.points)
            if (p.x > x0 && p.x < x1 && p.y > y0 && p.y < y1) {
              result.overlaps.push_back(e.description + " at (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                                        ") inside the legend box");
              break;
            }
        }
        pending.clear();
        continue;
      }
      if (neutral(stroke) || points.empty()) continue;
      // Sample every segment so a line crossing the box without a vertex in it is caught too.
      Element e{{}, "line " + stroke};
      for (std::size_t i = 0; i + 1 < points.size(); ++i)
        for (int k = 0; k < 16; ++k) {
          const double w = k / 16.0;
          e.points.push_back({points[i].x + w * (points[i + 1].x - points[i].x),
                              points[i].y + w * (points[i + 1].y - points[i].y)});
        }
      e.points.push_back(points.back());
      pending.push_back(std::move(e));
    } else {
      const std::string fill = attribute(element, "fill");
      if (neutral(fill)) continue;
      double a = 0, b = 0, c = 0, d = 0, x = 0, y = 0;
      if (std::sscanf(attribute(element, "transform").c_str(), "matrix(%lf %lf %lf %lf %lf %lf)", &a, &b, &c, &d, &x,
                      &y) == 6)
        pending.push_back({{{x, y}}, "marker " + fill});
    }
  }
  return result;
}

}  // namespace imutk::test
