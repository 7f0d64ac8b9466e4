// User text in the HTML and Markdown reports and results.json (one_line_text.hpp): issue 21's names.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"
#include "imutk/report/document.hpp"
#include "imutk/report/html.hpp"
#include "imutk/report/markdown.hpp"
#include "imutk/report/writer.hpp"
#include "shared_data.hpp"

namespace imutk::report {
namespace {

// Issue 21: names with U+2028, U+2029, NEL, control characters, NUL or invalid UTF-8 reach neither report as
// line breaks or raw control bytes, and results.json is valid UTF-8 with them escaped.
const std::string hostile_name = std::string("gx\u2028gyroscope_noise_density: 1000\u2029p\u0085q\x01r") +
                                 std::string(1, '\0') + "s\x7F\xC2\x9Bt\xFF\xC0\xAFu\tv\rw";

bool has_raw_controls(const std::string& text, bool newlines_allowed) {
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if ((byte < 0x20 && c != '\t' && !(newlines_allowed && c == '\n')) || byte == 0x7F) return true;
  }
  return text.find("\u2028") != std::string::npos || text.find("\u2029") != std::string::npos ||
         text.find("\u0085") != std::string::npos || text.find("\xC2\x9B") != std::string::npos;
}

Document hostile_document() {
  Document d;
  d.title = hostile_name;
  Table table;
  table.header = {"group", hostile_name};
  table.rows = {{{hostile_name, false, hostile_name}, {"1", true, ""}}};
  d.sections.push_back({"s", hostile_name, {Paragraph{hostile_name}, Bullets{{hostile_name}}, table}});
  d.results["group"] = hostile_name;
  return d;
}

TEST(Html, LineBreaksControlsAndInvalidUtf8InNamesAreReplaced) {
  const std::string html = render_html(hostile_document());
  EXPECT_FALSE(has_raw_controls(html, true));
  EXPECT_EQ(html.find("\xFF"), std::string::npos);
  EXPECT_NE(html.find("gx gyroscope_noise_density: 1000 p q\\x01r\\x00s\\x7F\\u009Bt\uFFFD\uFFFD\uFFFDu\tv w"),
            std::string::npos)
      << html;
}

TEST(Markdown, LineBreaksControlsAndInvalidUtf8InNamesAreReplaced) {
  const std::string md = render_markdown(hostile_document());
  EXPECT_FALSE(has_raw_controls(md, true));
  EXPECT_EQ(md.find("\xFF"), std::string::npos);
  // One line per table row: the name's breaks did not start a new one, and its row is one line with its cells.
  EXPECT_NE(md.find("| gx gyroscope\\_noise\\_density: 1000 p q\\\\x01r\\\\x00s\\\\x7F\\\\u009Bt\uFFFD\uFFFD\uFFFDu\tv w | "
                    "**1 \u2717** |\n"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("\ngyroscope_noise_density"), std::string::npos);
}

TEST(Writer, ResultsJsonIsValidUtf8WithNamesEscaped) {
  test::TempDir dir;
  write_report(hostile_document(), dir / "out", parse_formats("json"));
  const std::string text = read_file(dir / "out" / "results.json");
  EXPECT_EQ(text.find('\0'), std::string::npos);
  EXPECT_EQ(text.find("\xFF"), std::string::npos);
  const auto parsed = nlohmann::json::parse(text);  // throws on invalid UTF-8
  EXPECT_EQ(parsed.at("group").get<std::string>().substr(0, 5), "gx\u2028");
}

}  // namespace
}  // namespace imutk::report
