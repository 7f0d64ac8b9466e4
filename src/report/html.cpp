#include "imutk/report/html.hpp"

#include <cctype>
#include <cstddef>

#include "imutk/core/error.hpp"
#include "one_line_text.hpp"

namespace imutk::report {
namespace {

// Appends the parts in turn (GCC 12 reports a false -Wrestrict on literal + std::string chains).
template <typename... Parts>
void put(std::string& out, const Parts&... parts) {
  (out.append(parts), ...);
}


constexpr const char* kStyle = R"(
body { font-family: system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; max-width: 1100px; margin: 2em auto;
       padding: 0 1em; color: #1a1a1a; line-height: 1.45; }
h1 { margin-bottom: 0.1em; } .subtitle { color: #555; margin-top: 0; }
h2 { border-bottom: 1px solid #ddd; padding-bottom: 0.2em; margin-top: 2em; }
nav ul { columns: 2; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.9em; }
caption { text-align: left; font-weight: 600; padding-bottom: 0.4em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: right; }
th { background: #f3f3f3; } td:first-child, th:first-child, td.text { text-align: left; }
td.mismatch { background: #fde2e1; color: #8a1c14; font-weight: 600; }
.note { color: #555; font-size: 0.9em; }
figure { margin: 1.5em 0; } figure svg { max-width: 100%; height: auto; border: 1px solid #eee; }
figcaption { color: #333; font-size: 0.9em; }
)";

// Numbers (and their placeholders) are right-aligned, words left-aligned.
bool looks_numeric(const std::string& text) {
  if (text.empty()) return true;
  const auto c = static_cast<unsigned char>(text.front());
  return std::isdigit(c) || c == '-' || c == '+' || c == '.' || c == '<' || text.rfind("\u2014", 0) == 0 ||
         text == "yes" || text == "no" || text == "none" || text == "n/a" || text == "inf";
}

void append_block(std::string& out, const Block& block, const ProgressCallback& progress, std::size_t& figure,
                  std::size_t figures) {
  if (const auto* paragraph = std::get_if<Paragraph>(&block)) {
    put(out, "<p>", html_escape(paragraph->text), "</p>\n");
  } else if (const auto* bullets = std::get_if<Bullets>(&block)) {
    out += "<ul>\n";
    for (const auto& item : bullets->items) put(out, "<li>", html_escape(item), "</li>\n");
    out += "</ul>\n";
  } else if (const auto* table = std::get_if<Table>(&block)) {
    out += "<table>\n";
    if (!table->caption.empty()) put(out, "<caption>", html_escape(table->caption), "</caption>\n");
    out += "<thead><tr>";
    for (const auto& heading : table->header) put(out, "<th>", html_escape(heading), "</th>");
    out += "</tr></thead>\n<tbody>\n";
    for (const auto& row : table->rows) {
      out += "<tr>";
      for (const auto& cell : row) {
        out += cell.flagged ? "<td class=\"mismatch\"" : looks_numeric(cell.text) ? "<td" : "<td class=\"text\"";
        if (!cell.note.empty()) put(out, " title=\"", html_escape(cell.note), "\"");
        put(out, ">", html_escape(cell.text), cell.flagged ? " \u2717" : "", "</td>");
      }
      out += "</tr>\n";
    }
    out += "</tbody>\n</table>\n";
    if (!table->note.empty()) put(out, "<p class=\"note\">", html_escape(table->note), "</p>\n");
  } else if (const auto* block_figure = std::get_if<FigureBlock>(&block)) {
    report_progress(progress, static_cast<double>(figure) / static_cast<double>(figures),
                    "figure " + block_figure->file_stem);
    // "figure-": a section may be named like its figure (both "balance-prediction"); ids must stay unique.
    put(out, "<figure id=\"figure-", html_escape(block_figure->file_stem), "\">\n");
    out += inline_svg(figure::render(block_figure->figure, figure::Format::svg), "fig-" + block_figure->file_stem);
    put(out, "\n<figcaption>", html_escape(block_figure->caption), "</figcaption>\n</figure>\n");
    ++figure;
  }
}

}  // namespace

// User text first becomes one line of valid UTF-8 without control characters (one_line_text.hpp): NUL and the other
// controls are parse errors in HTML, and U+2028/U+2029/U+0085 break lines in browsers and text tools.
std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : one_line_text(text)) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string inline_svg(const std::string& svg_document, const std::string& id_prefix) {
  const auto start = svg_document.find("<svg");
  if (start == std::string::npos) throw ComputationError("figure renderer returned no <svg> element");
  std::string out;
  out.reserve(svg_document.size() - start + 256);
  const std::string_view svg(svg_document.data() + start, svg_document.size() - start);
  constexpr std::string_view markers[] = {"id=\"", "url(#", "href=\"#"};
  std::size_t at = 0;
  while (at < svg.size()) {
    std::size_t next = std::string_view::npos, length = 0;
    for (const auto marker : markers) {
      const auto found = svg.find(marker, at);
      if (found < next) {
        next = found;
        length = marker.size();
      }
    }
    if (next == std::string_view::npos) {
      out.append(svg.substr(at));
      break;
    }
    // "id=" must start an attribute (not e.g. "grid="), so require whitespace before it.
    const bool attribute = svg[next] != 'i' || (next > 0 && (svg[next - 1] == ' ' || svg[next - 1] == '\n' ||
                                                           svg[next - 1] == '\t'));
    out.append(svg.substr(at, next - at + length));
    if (attribute) put(out, id_prefix, "-");
    at = next + length;
  }
  return out;
}

std::string render_html(const Document& document, const ProgressCallback& progress) {
  std::size_t figures = 0;
  for (const auto& section : document.sections)
    for (const auto& block : section.blocks) figures += std::holds_alternative<FigureBlock>(block) ? 1 : 0;
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  put(out, "<title>", html_escape(document.title), "</title>\n<style>", kStyle, "</style>\n</head>\n<body>\n");
  put(out, "<h1>", html_escape(document.title), "</h1>\n");
  if (!document.subtitle.empty()) put(out, "<p class=\"subtitle\">", html_escape(document.subtitle), "</p>\n");
  out += "<nav><ul>\n";
  for (const auto& section : document.sections)
    put(out, "<li><a href=\"#", html_escape(section.id), "\">", html_escape(section.title), "</a></li>\n");
  out += "</ul></nav>\n";
  std::size_t figure = 0;
  for (const auto& section : document.sections) {
    put(out, "<section id=\"", html_escape(section.id), "\">\n<h2>", html_escape(section.title), "</h2>\n");
    for (const auto& block : section.blocks) append_block(out, block, progress, figure, figures);
    out += "</section>\n";
  }
  out += "</body>\n</html>\n";
  report_progress(progress, 1.0, "html");
  return out;
}

}  // namespace imutk::report
