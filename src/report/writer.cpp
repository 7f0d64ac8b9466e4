#include "imutk/report/writer.hpp"

#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"
#include "imutk/report/html.hpp"
#include "imutk/report/markdown.hpp"

namespace imutk::report {

OutputFormats parse_formats(const std::string& list) {
  OutputFormats formats{false, false, false};
  std::size_t start = 0;
  while (start <= list.size()) {
    const auto end = std::min(list.find(',', start), list.size());
    const std::string name = list.substr(start, end - start);
    if (name == "html") formats.html = true;
    else if (name == "md" || name == "markdown") formats.markdown = true;
    else if (name == "json") formats.json = true;
    else throw UsageError("unknown report format \"" + name + "\" (accepted: html, md, json)");
    start = end + 1;
  }
  return formats;
}

WriteSummary write_report(const Document& document, const std::filesystem::path& folder,
                          const OutputFormats& formats, const ProgressCallback& progress) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw IoError("cannot create " + folder.string() + ": " + error.message());
  WriteSummary summary;
  const auto write = [&](const std::filesystem::path& path, const std::string& content) {
    write_file_atomically(path, content);
    summary.files.push_back(path);
  };
  const double parts = (formats.html ? 1.0 : 0.0) + (formats.markdown ? 1.0 : 0.0);
  double done = 0.0;
  const auto part_progress = [&](double fraction, std::string_view stage) {
    report_progress(progress, parts > 0 ? (done + fraction) / parts : 1.0, stage);
  };
  if (formats.json) write(folder / "results.json", document.results.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  if (formats.html) {
    write(folder / "report.html", render_html(document, part_progress));
    done += 1.0;
  }
  if (formats.markdown) {
    std::filesystem::create_directories(folder / "figures", error);
    if (error) throw IoError("cannot create " + (folder / "figures").string() + ": " + error.message());
    std::size_t figures = 0, figure_index = 0;
    for (const auto& section : document.sections)
      for (const auto& block : section.blocks) figures += std::holds_alternative<FigureBlock>(block) ? 1 : 0;
    for (const auto& section : document.sections)
      for (const auto& block : section.blocks)
        if (const auto* figure = std::get_if<FigureBlock>(&block)) {
          part_progress(static_cast<double>(figure_index++) / static_cast<double>(figures), "figure " + figure->file_stem);
          // SVG for the report, PNG beside it for slides and reviewers' tools that do not take SVG.
          for (const char* extension : {".svg", ".png"}) {
            const auto path = folder / "figures" / (figure->file_stem + extension);
            figure::save(figure->figure, path);
            summary.files.push_back(path);
          }
        }
    write(folder / "report.md", render_markdown(document, "figures"));
  }
  report_progress(progress, 1.0, "report written");
  return summary;
}

}  // namespace imutk::report
