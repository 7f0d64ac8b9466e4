#pragma once
// A report as a list of sections of plain blocks (paragraphs, bullet lists, tables, figures), rendered to HTML and
// Markdown by html.hpp and markdown.hpp, plus the machine-readable results written as results.json.
// Other analyses extend a report additively: build a Section and insert it (e.g. before "provenance"), and add
// their figures under their own key of `results`.
#include <nlohmann/json.hpp>

#include <string>
#include <variant>
#include <vector>

#include "imutk/figure/figure.hpp"

namespace imutk::report {

struct Paragraph {
  std::string text;  // plain text; renderers escape it
};

struct Bullets {
  std::vector<std::string> items;
};

struct Cell {
  std::string text;
  bool flagged = false;  // drawn as a mismatch (e.g. a published figure the data does not support)
  std::string note;      // shown on hover in HTML, after the text in Markdown when flagged
};

struct Table {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<Cell>> rows;
  std::string note;  // a line below the table
};

struct FigureBlock {
  std::string file_stem;  // Markdown writes figures/<file_stem>.svg; the HTML element id is figure-<file_stem>
  std::string caption;
  figure::Figure figure;
};

using Block = std::variant<Paragraph, Bullets, Table, FigureBlock>;

struct Section {
  std::string id;  // stable anchor: "table-4-1", "tests", "provenance", ...
  std::string title;
  std::vector<Block> blocks;
};

struct Document {
  std::string title;
  std::string subtitle;
  std::vector<Section> sections;
  nlohmann::ordered_json results = nlohmann::ordered_json::object();

  // Inserts `section` before the section with id `before`, or appends it when there is none.
  // Throws UsageError when a section with the same id exists.
  void insert_section(Section section, const std::string& before = "provenance");
  // The section with this id, or nullptr.
  [[nodiscard]] Section* find(const std::string& id);
};

}  // namespace imutk::report
