#pragma once
// Writes a Document to a folder: report.html, report.md with figures/<stem>.svg and .png, results.json. The set is
// built in a staging folder "<folder>.tmp.<pid>" beside it and put in place by one rename (Linux renameat2
// RENAME_EXCHANGE), so a reader sees the old set or the new set, never a mix, whatever stops the run (an error, a
// full disk, SIGKILL: the old folder stays and the next run removes the staging folder, core/atomic_file.hpp). What
// the folder holds besides the report's own files is carried into the new one (hard links); report files of a
// format not asked for this time are not (they would belong to the old set).
#include <filesystem>
#include <vector>

#include "imutk/core/progress.hpp"
#include "imutk/report/document.hpp"

namespace imutk::report {

struct OutputFormats {
  bool html = true;
  bool markdown = true;
  bool json = true;
};

// Parses "html,md,json" (any subset, comma-separated); throws UsageError naming an unknown format.
OutputFormats parse_formats(const std::string& list);

struct WriteSummary {
  std::vector<std::filesystem::path> files;  // everything written, in order
};

WriteSummary write_report(const Document& document, const std::filesystem::path& folder,
                          const OutputFormats& formats = {}, const ProgressCallback& progress = {});

}  // namespace imutk::report
