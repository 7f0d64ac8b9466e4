// The report document and its renderers: section insertion, escaping, inline SVG ids, Markdown tables, formats.
#include <gtest/gtest.h>

#include <fstream>

#include "imutk/core/error.hpp"
#include "imutk/report/document.hpp"
#include "imutk/report/format.hpp"
#include "imutk/report/html.hpp"
#include "imutk/report/markdown.hpp"
#include "imutk/report/writer.hpp"
#include "shared_data.hpp"

namespace imutk::report {
namespace {

Document small_document() {
  Document d;
  d.title = "T <1>";
  d.sections.push_back({"summary", "Findings", {Bullets{{"E is quieter than A, p = 0.01"}}}});
  Table table;
  table.header = {"group", "published"};
  table.rows = {{{"A", false, ""}, {"44.44", true, "data give 44.57"}}, {{"B | C", false, ""}, {"0.92", false, ""}}};
  d.sections.push_back({"table", "Table", {Paragraph{"a & b"}, table}});
  d.sections.push_back({"provenance", "Provenance", {Paragraph{"made by a test"}}});
  return d;
}

TEST(Document, SectionsInsertBeforeProvenanceByDefault) {
  Document d = small_document();
  d.insert_section({"predicted-balance", "Predicted balance performance", {Paragraph{"sim"}}});
  ASSERT_EQ(d.sections.size(), 4u);
  EXPECT_EQ(d.sections[2].id, "predicted-balance");
  EXPECT_EQ(d.sections[3].id, "provenance");
  d.insert_section({"appendix", "Appendix", {}}, "absent");
  EXPECT_EQ(d.sections.back().id, "appendix");
  EXPECT_THROW(d.insert_section({"summary", "again", {}}), UsageError);
  ASSERT_NE(d.find("table"), nullptr);
  EXPECT_EQ(d.find("nope"), nullptr);
}

// placement-compare --simulate names its section and its figure alike; the HTML ids must not collide.
TEST(Html, SectionAndFigureOfTheSameNameKeepUniqueIds) {
  Document d = small_document();
  figure::Panel panel;
  panel.series.push_back({"s", {0.0, 1.0}, {1.0, 2.0}, {}, {}, figure::Style::line, -1});
  figure::Figure f;
  f.panels.push_back(panel);
  d.insert_section({"prediction", "Prediction", {FigureBlock{"prediction", "caption", f}}});
  const std::string html = render_html(d);
  std::size_t count = 0;
  for (auto at = html.find("id=\"prediction\""); at != std::string::npos; at = html.find("id=\"prediction\"", at + 1))
    ++count;
  EXPECT_EQ(count, 1u);
  EXPECT_NE(html.find("<figure id=\"figure-prediction\">"), std::string::npos);
}

TEST(Html, EscapesTextAndMarksMismatches) {
  const std::string html = render_html(small_document());
  EXPECT_NE(html.find("<title>T &lt;1&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("<p>a &amp; b</p>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"mismatch\" title=\"data give 44.57\">44.44 \u2717</td>"), std::string::npos);
  EXPECT_NE(html.find("<section id=\"provenance\">"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"#table\">Table</a>"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos);  // no external references at all
}

TEST(Html, InlineSvgDropsThePrologAndPrefixesIds) {
  const std::string svg =
      "<?xml version=\"1.0\"?>\n<!DOCTYPE svg>\n<svg viewBox=\"0 0 1 1\">\n<clipPath id=\"c0\"/>"
      "<text clip-path=\"url(#c0)\" grid=\"x\">t</text><use href=\"#c0\"/></svg>";
  const std::string inlined = inline_svg(svg, "fig-a");
  EXPECT_EQ(inlined.rfind("<svg", 0), 0u);
  EXPECT_NE(inlined.find("<clipPath id=\"fig-a-c0\"/>"), std::string::npos) << inlined;
  EXPECT_NE(inlined.find("clip-path=\"url(#fig-a-c0)\""), std::string::npos) << inlined;
  EXPECT_NE(inlined.find("href=\"#fig-a-c0\""), std::string::npos) << inlined;
  EXPECT_NE(inlined.find("grid=\"x\""), std::string::npos);
  EXPECT_THROW(inline_svg("<html/>", "x"), ComputationError);
}

TEST(Markdown, TablesEscapePipesAndBoldMismatches) {
  const std::string md = render_markdown(small_document());
  EXPECT_NE(md.find("# T &lt;1&gt;\n"), std::string::npos) << md;  // escaped since issue 13 (#16)
  EXPECT_NE(md.find("| group | published |\n| --- | ---: |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| A | **44.44 \u2717** |"), std::string::npos) << md;
  EXPECT_NE(md.find("| B \\| C | 0.92 |"), std::string::npos) << md;
  EXPECT_NE(md.find("- E is quieter than A, p = 0.01\n"), std::string::npos);
}

TEST(Format, NumbersAndPValues) {
  EXPECT_EQ(fixed(0.91988, 2), "0.92");
  EXPECT_EQ(fixed(-0.0001, 2), "0.00");
  EXPECT_EQ(p_value(0.0123456), "0.0123");
  EXPECT_EQ(p_value(3.4e-7), "3.4e-07");
  EXPECT_EQ(p_phrase(0.5), "p = 0.5");
  EXPECT_EQ(p_phrase(0.0), "p < 1e-300");
}

TEST(Writer, FormatsAndFiles) {
  const OutputFormats some = parse_formats("json,md");
  EXPECT_TRUE(some.json && some.markdown && !some.html);
  EXPECT_THROW(parse_formats("html,pdf"), UsageError);
  test::TempDir dir;
  Document d = small_document();
  d.results["answer"] = 42;
  const WriteSummary written = write_report(d, dir / "out", parse_formats("json,html"));
  ASSERT_EQ(written.files.size(), 2u);
  std::ifstream json(dir / "out" / "results.json");
  const auto parsed = nlohmann::json::parse(json);
  EXPECT_EQ(parsed.at("answer"), 42);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "report.html"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "report.md"));
}


// Finding 3 of issue 13: "%.*f" with a precision of INT_MAX formatted for 207 s into 10 GB; precision is capped
// and the text is as long as it needs (1e300 in full, not cut at a fixed buffer).
TEST(Format, HugePrecisionAndMagnitudeAreBounded) {
  EXPECT_EQ(fixed(0.5, 2147483647).size(), 42u);  // "0." and 40 digits
  EXPECT_EQ(fixed(1e300, 2).size(), 304u);
  EXPECT_EQ(significant(1.0 / 3.0, 2147483647).size(), 42u);
}

// Finding 16: user text (group names, labels) in the Markdown report is text, never markup or raw HTML.
TEST(Markdown, UserTextCannotBecomeMarkupOrHtml) {
  Document document;
  document.title = "Study <script>alert(1)</script>";
  Section section;
  section.id = "s";
  section.title = "Group [x](javascript:alert(1))\n# injected";
  section.blocks.push_back(Paragraph{"*bold* _em_ `code` <img src=x onerror=alert(1)> & |"});
  document.sections.push_back(section);
  const std::string md = render_markdown(document);
  EXPECT_EQ(md.find("<script"), std::string::npos) << md;
  EXPECT_EQ(md.find("<img"), std::string::npos) << md;
  EXPECT_EQ(md.find("\n# injected"), std::string::npos) << md;
  EXPECT_NE(md.find("\\[x\\](javascript:alert(1))"), std::string::npos) << md;
  EXPECT_NE(md.find("\\*bold\\* \\_em\\_ \\`code\\` &lt;img src=x onerror=alert(1)&gt; &amp; \\|"), std::string::npos) << md;
}

}  // namespace
}  // namespace imutk::report
