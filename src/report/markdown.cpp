#include "imutk/report/markdown.hpp"

#include <string_view>

#include "one_line_text.hpp"

namespace imutk::report {
namespace {

// Appends the parts in turn (GCC 12 reports a false -Wrestrict on literal + std::string chains).
template <typename... Parts>
void put(std::string& out, const Parts&... parts) {
  (out.append(parts), ...);
}


// The document's text is plain text (names and labels come from the user's manifest): every character Markdown
// would read as markup is backslash-escaped (CommonMark 2.4), <, > and & become entities so that no raw HTML
// survives, and line breaks of every kind (U+2028 and NEL too), which would end a table row or start a heading or
// list, become spaces; control characters become visible \xNN and invalid UTF-8 U+FFFD (one_line_text.hpp).
std::string plain(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : one_line_text(text)) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (std::string_view("\\`*_[]|~#!").find(c) != std::string_view::npos) out.append(1, '\\').append(1, c);
    else out += c;
  }
  return out;
}

}  // namespace

std::string render_markdown(const Document& document, const std::string& figure_dir) {
  std::string out;
  put(out, "# ", plain(document.title), "\n\n");
  if (!document.subtitle.empty()) put(out, "_", plain(document.subtitle), "_\n\n");
  for (const auto& section : document.sections) {
    put(out, "## ", plain(section.title), "\n\n");
    for (const auto& block : section.blocks) {
      if (const auto* paragraph = std::get_if<Paragraph>(&block)) {
        put(out, plain(paragraph->text), "\n\n");
      } else if (const auto* bullets = std::get_if<Bullets>(&block)) {
        for (const auto& item : bullets->items) put(out, "- ", plain(item), "\n");
        out += "\n";
      } else if (const auto* table = std::get_if<Table>(&block)) {
        if (!table->caption.empty()) put(out, "**", plain(table->caption), "**\n\n");
        out += "|";
        for (const auto& heading : table->header) put(out, " ", plain(heading), " |");
        out += "\n|";
        for (std::size_t i = 0; i < table->header.size(); ++i) out += i == 0 ? " --- |" : " ---: |";
        out += "\n";
        for (const auto& row : table->rows) {
          out += "|";
          for (const auto& cell : row)
            if (cell.flagged) put(out, " **", plain(cell.text), " \u2717** |");
            else put(out, " ", plain(cell.text), " |");
          out += "\n";
        }
        out += "\n";
        if (!table->note.empty()) put(out, "_", plain(table->note), "_\n\n");
      } else if (const auto* figure = std::get_if<FigureBlock>(&block)) {
        put(out, "![", plain(figure->caption), "](", figure_dir, "/", figure->file_stem, ".svg)\n\n");
        put(out, "_", plain(figure->caption), "_\n\n");
      }
    }
  }
  return out;
}

}  // namespace imutk::report
