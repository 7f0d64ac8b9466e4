#include "imutk/report/writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"
#include "imutk/report/html.hpp"
#include "imutk/report/markdown.hpp"

namespace imutk::report {
namespace {

namespace fs = std::filesystem;

// The report's own entries in its folder. Everything else there (placement-compare --demo's data/, a user's notes)
// is carried into the new folder, so that only the report's set changes.
bool is_report_entry(const fs::path& name) {
  for (const char* entry : {"results.json", "report.html", "report.md", "figures", staging_marker})
    if (name == entry) return true;
  return false;
}

void sync_folder(const fs::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw IoError("cannot open folder " + folder.string() + " to flush it: " + std::strerror(errno));
  const bool ok = ::fsync(fd) == 0 || errno == EINVAL;
  const int saved = errno;
  ::close(fd);
  if (!ok) throw IoError("cannot flush folder " + folder.string() + " to disk: " + std::strerror(saved));
}

// The folder's real location (links followed, "out/" and "." named by their final component), so that the staging
// folder is its sibling on the same file system.
fs::path real_folder(const fs::path& folder) {
  std::error_code ec;
  fs::path real = fs::weakly_canonical(fs::absolute(folder, ec), ec);
  if (ec) throw IoError("cannot resolve the report folder " + folder.string() + ": " + ec.message());
  if (!real.has_filename()) real = real.parent_path();
  return real;
}

// A folder "<name>.tmp.<pid>" beside the report folder, marked as staging (core/atomic_file.hpp) so that the
// next run removes it if this one is killed; removed on destruction unless it was swapped into place.
class StagingFolder {
 public:
  explicit StagingFolder(const fs::path& final) : final_(final) {
    path_ = final.parent_path() / (final.filename().string() + ".tmp." + std::to_string(::getpid()));
    std::error_code ec;
    fs::remove_all(path_, ec);
    fs::create_directories(path_, ec);
    if (ec) throw IoError("cannot create " + path_.string() + ": " + ec.message());
    write_file_atomically(path_ / staging_marker, "");
  }
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;
  ~StagingFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  [[nodiscard]] const fs::path& path() const noexcept { return path_; }

  // Puts the staged set in place of the old folder in one rename, after carrying over what is not the report's.
  // Where the file system cannot exchange two folders atomically (renameat2 RENAME_EXCHANGE), the old folder is
  // renamed aside and the new one into place: a reader may then find no folder for an instant, never a mix.
  void commit() {
    std::error_code ec;
    const bool replacing = fs::is_directory(final_, ec);
    if (replacing && holds_working_folder()) return replace_entries();
    if (replacing) {
      carry_over();
      // Marks the old set too before it moves to the staging name, so that a kill after the exchange leaves a
      // folder the next run recognises and removes.
      write_file_atomically(final_ / staging_marker, "");
    }
    fs::remove(path_ / staging_marker, ec);
    sync_folder(path_);
    if (!replacing) {
      rename(path_, final_);
    } else if (::renameat2(AT_FDCWD, path_.c_str(), AT_FDCWD, final_.c_str(), RENAME_EXCHANGE) != 0) {
      if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
        throw IoError("cannot put " + path_.string() + " in place of " + final_.string() + ": " + std::strerror(errno));
      const fs::path aside = final_.parent_path() / (final_.filename().string() + ".old.tmp." + std::to_string(::getpid()));
      rename(final_, aside);
      rename(path_, final_);
      rename(aside, path_);
    }
    fs::remove(final_ / staging_marker, ec);
    sync_folder(final_.parent_path());
    // path_ now holds the old set, removed by the destructor.
  }

 private:
  static void rename(const fs::path& from, const fs::path& to) {
    std::error_code ec;
    fs::rename(from, to, ec);
    if (ec) throw IoError("cannot rename " + from.string() + " to " + to.string() + ": " + ec.message());
  }

  // Renaming the working folder (or one above it) away would leave this process and the user's shell in a deleted
  // folder: there the staged entries replace the old ones one by one (a failure before this still changes nothing).
  [[nodiscard]] bool holds_working_folder() const {
    std::error_code ec;
    const fs::path here = fs::weakly_canonical(fs::current_path(ec), ec);
    return !ec && std::mismatch(final_.begin(), final_.end(), here.begin(), here.end()).first == final_.end();
  }

  void replace_entries() const {
    std::error_code ec;
    for (const char* name : {"results.json", "report.html", "report.md", "figures"}) {
      const fs::path staged = path_ / name, old = final_ / name;
      if (fs::is_directory(fs::symlink_status(old, ec))) fs::remove_all(old, ec);
      if (fs::exists(fs::symlink_status(staged, ec))) rename(staged, old);
      else fs::remove(old, ec);  // not produced this time: the old one would not belong to the new set
    }
    sync_folder(final_);
  }

  // Hard links where the file system allows them (the staging folder is a sibling), else copies.
  void carry_over() const {
    std::error_code ec;
    for (fs::directory_iterator it(final_, ec), end; !ec && it != end; it.increment(ec)) {
      if (is_report_entry(it->path().filename())) continue;
      const fs::path to = path_ / it->path().filename();
      std::error_code linked;
      fs::copy(it->path(), to, fs::copy_options::recursive | fs::copy_options::copy_symlinks |
                                   fs::copy_options::create_hard_links, linked);
      if (linked) {
        fs::remove_all(to, linked);
        std::error_code copied;
        fs::copy(it->path(), to, fs::copy_options::recursive | fs::copy_options::copy_symlinks, copied);
        if (copied) throw IoError("cannot carry " + it->path().string() + " into the new report: " + copied.message());
      }
    }
    if (ec) throw IoError("cannot list " + final_.string() + ": " + ec.message());
  }

  fs::path final_;
  fs::path path_;
};

}  // namespace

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
  const fs::path final = real_folder(folder);
  std::error_code error;
  fs::create_directories(final.parent_path(), error);
  if (error) throw IoError("cannot create " + final.parent_path().string() + ": " + error.message());
  StagingFolder staging(final);
  const fs::path& out = staging.path();
  WriteSummary summary;
  const auto write = [&](const char* name, const std::string& content) {
    write_file_atomically(out / name, content);
    summary.files.push_back(folder / name);
  };
  const double parts = (formats.html ? 1.0 : 0.0) + (formats.markdown ? 1.0 : 0.0);
  double done = 0.0;
  const auto part_progress = [&](double fraction, std::string_view stage) {
    report_progress(progress, parts > 0 ? (done + fraction) / parts : 1.0, stage);
  };
  if (formats.json) write("results.json", document.results.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  if (formats.html) {
    write("report.html", render_html(document, part_progress));
    done += 1.0;
  }
  if (formats.markdown) {
    fs::create_directories(out / "figures", error);
    if (error) throw IoError("cannot create " + (out / "figures").string() + ": " + error.message());
    std::size_t figures = 0, figure_index = 0;
    for (const auto& section : document.sections)
      for (const auto& block : section.blocks) figures += std::holds_alternative<FigureBlock>(block) ? 1 : 0;
    for (const auto& section : document.sections)
      for (const auto& block : section.blocks)
        if (const auto* figure = std::get_if<FigureBlock>(&block)) {
          part_progress(static_cast<double>(figure_index++) / static_cast<double>(figures), "figure " + figure->file_stem);
          // SVG for the report, PNG beside it for slides and reviewers' tools that do not take SVG.
          for (const char* extension : {".svg", ".png"}) {
            const std::string name = figure->file_stem + extension;
            figure::save(figure->figure, out / "figures" / name);
            summary.files.push_back(folder / "figures" / name);
          }
        }
    write("report.md", render_markdown(document, "figures"));
  }
  staging.commit();
  report_progress(progress, 1.0, "report written");
  return summary;
}

}  // namespace imutk::report
