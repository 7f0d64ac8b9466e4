#include "imutk/figure/figure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"
#include "shared_data.hpp"
#include "svg_legend.hpp"

namespace imutk::figure {
namespace {

std::string as_svg_entities(const std::string& text) {
  std::string encoded;
  char buffer[16];
  for (unsigned char c : text) {
    std::snprintf(buffer, sizeof buffer, "&#x%x;", c);
    encoded += buffer;
  }
  return encoded;
}

Figure allan_like_figure() {
  Panel panel;
  panel.title = "Allan deviation #1";
  panel.x_label = "tau [s]";
  panel.y_label = "sigma [deg/s]";
  panel.log_x = panel.log_y = true;
  Series measured{.label = "oadev gx", .style = Style::line_points};
  Series model{.label = "fit", .style = Style::dashed};
  for (int i = 0; i < 12; ++i) {
    const double tau = std::pow(2.0, i);
    measured.x.push_back(tau);
    measured.y.push_back(0.01 / std::sqrt(tau));
    measured.y_lo.push_back(0.009 / std::sqrt(tau));
    measured.y_hi.push_back(0.011 / std::sqrt(tau));
    model.x.push_back(tau);
    model.y.push_back(0.01 / std::sqrt(tau));
  }
  panel.series = {measured, model};
  return Figure{.panels = {panel}};
}

TEST(Figure, SvgContainsTheDrawnSeriesAndLabels) {
  const std::string svg = render(allan_like_figure(), Format::svg);
  ASSERT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("<polyline"), std::string::npos) << "the series lines must be drawn";
  // PLplot's svg driver keeps text as text, each character written as a hexadecimal entity.
  EXPECT_NE(svg.find(as_svg_entities("oadev gx")), std::string::npos);
  EXPECT_NE(svg.find(as_svg_entities("Allan deviation #1")), std::string::npos)
      << "a literal '#' must survive PLplot's escape";
}

TEST(Figure, PngAndPdfHaveTheirSignatures) {
  const std::string png = render(allan_like_figure(), Format::png);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const std::string pdf = render(allan_like_figure(), Format::pdf);
  EXPECT_EQ(pdf.substr(0, 5), "%PDF-");
}

TEST(Figure, SeveralPanelsMakeATallerPage) {
  Figure one = allan_like_figure();
  Figure two = one;
  two.panels.push_back(one.panels.front());
  const std::string svg_one = render(one, Format::svg);
  const std::string svg_two = render(two, Format::svg);
  EXPECT_GT(svg_two.size(), svg_one.size() * 3 / 2);
}

TEST(Figure, NonPositiveValuesAreLeftOutOfLogAxes) {
  Figure figure = allan_like_figure();
  figure.panels[0].series[1].y[3] = 0.0;
  figure.panels[0].series[1].y[4] = std::nan("");
  EXPECT_NO_THROW(render(figure, Format::svg));
}

TEST(Figure, CategoricalAxisWritesTheCategoryNames) {
  Panel panel{.title = "std per group", .x_label = "placement", .y_label = "std [deg]"};
  panel.x_categories = {"A", "B", "E (motor off)"};
  panel.x_range = Range{-0.5, 2.5};
  panel.legend_position = LegendPosition::bottom_left;
  panel.series.push_back(Series{.label = "pooled std", .x = {0, 1, 2}, .y = {0.92, 0.87, 0.11}, .style = Style::points});
  const std::string svg = render(Figure{.panels = {panel}}, Format::svg);
  EXPECT_NE(svg.find(as_svg_entities("E (motor off)")), std::string::npos);
  // Numeric tick labels are replaced: "2" as a lone tick label must not appear on the categorical axis.
  EXPECT_EQ(svg.find(">" + as_svg_entities("2") + "<"), std::string::npos);
}

TEST(Figure, BadFiguresAreUsageErrors) {
  EXPECT_THROW(render(Figure{}, Format::svg), UsageError);
  Figure mismatched = allan_like_figure();
  mismatched.panels[0].series[0].y.pop_back();
  EXPECT_THROW(render(mismatched, Format::svg), UsageError);
  Figure bad_bars = allan_like_figure();
  bad_bars.panels[0].series[0].y_hi.pop_back();
  EXPECT_THROW(render(bad_bars, Format::svg), UsageError);
  Figure bad_range = allan_like_figure();
  bad_range.panels[0].y_range = Range{0.0, 1.0};
  EXPECT_THROW(render(bad_range, Format::svg), UsageError);
}

TEST(Figure, SaveChoosesTheFormatByExtension) {
  test::TempDir dir;
  save(allan_like_figure(), dir / "a.svg");
  save(allan_like_figure(), dir / "a.PNG");
  EXPECT_NE(read_file(dir / "a.svg").find("<svg"), std::string::npos);
  EXPECT_EQ(read_file(dir / "a.PNG").substr(1, 3), "PNG");
  EXPECT_THROW(save(allan_like_figure(), dir / "a.jpg"), UsageError);
  EXPECT_FALSE(std::filesystem::exists(dir / "a.jpg"));
}

}  // namespace
}  // namespace imutk::figure

namespace imutk::figure {
namespace {

// A panel whose points fill the whole plot area, so any legend inside it covers some.
Figure filled_figure(LegendPosition position) {
  Panel panel;
  panel.title = "filled";
  Series points{"every point", {}, {}, {}, {}, Style::points, 0, 0};
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j) points.x.push_back(i), points.y.push_back(j);
  panel.series.push_back(points);
  panel.series.push_back(Series{"a line across", {0, 20}, {10, 10}, {}, {}, Style::line, 1, -1});
  panel.legend_position = position;
  Figure figure;
  figure.panels.push_back(panel);
  return figure;
}

// The geometric legend check finds the box and the covered points when the legend is inside, and none when it is
// beside the plot (the default).
TEST(FigureLegend, InsideLegendCoversDataOutsideLegendDoesNot) {
  const auto inside = test::check_legends(render(filled_figure(LegendPosition::top_right), Format::svg));
  EXPECT_EQ(inside.legends, 1);
  EXPECT_FALSE(inside.overlaps.empty());
  const auto outside = test::check_legends(render(filled_figure(LegendPosition::outside_right), Format::svg));
  EXPECT_EQ(outside.legends, 1);
  EXPECT_GT(outside.data_elements, 400);
  EXPECT_TRUE(outside.overlaps.empty()) << outside.overlaps.front();
}

TEST(FigureLegend, PanelsInAGridKeepThePageAsTallAsItsRows) {
  Figure figure = filled_figure(LegendPosition::outside_right);
  for (int i = 0; i < 3; ++i) figure.panels.push_back(figure.panels.front());
  figure.columns = 2;
  const std::string svg = render(figure, Format::svg);
  EXPECT_NE(svg.find("height=\"1200pt\""), std::string::npos);  // two rows of 600, not four
  EXPECT_EQ(test::check_legends(svg).legends, 4);
}

}  // namespace
}  // namespace imutk::figure
