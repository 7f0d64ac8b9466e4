#include "cli.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>

#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/number_format.hpp"

namespace imutk::cli {

int run(CLI::App& app, int argc, char** argv, const std::function<void()>& body) {
  const std::string name = app.get_name();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForVersion& version) {
    return app.exit(version);
  } catch (const CLI::ParseError& error) {
    std::cerr << name << ": error: " << error.what() << " (run with --help for usage)\n";
    return static_cast<int>(ExitCode::usage);
  }
  try {
    body();
    return static_cast<int>(ExitCode::ok);
  } catch (const Error& error) {
    std::cerr << name << ": error: " << error.what() << "\n";
    return static_cast<int>(error.exit_code());
  } catch (const std::bad_alloc&) {
    std::cerr << name << ": error: out of memory\n";
    return static_cast<int>(ExitCode::failure);
  } catch (const std::exception& error) {
    std::cerr << name << ": error: " << error.what() << "\n";
    return static_cast<int>(ExitCode::failure);
  }
}

void add_version(CLI::App& app) { app.set_version_flag("--version", app.get_name() + " " IMUTK_VERSION); }

const CLI::Validator& confidence_level() {
  static const CLI::Validator validator(
      [](std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value) || !(value > 0.0 && value < 1.0))
          return "must be strictly between 0 and 1 (e.g. 0.683, 0.95), got " + text;
        return {};
      },
      "LEVEL in (0, 1)");
  return validator;
}

void require_output_folders(std::initializer_list<std::string> paths) {
  for (const std::string& path : paths)
    if (path != "none") require_output_folder(path);
}

void require_finite(std::initializer_list<std::pair<const char*, std::optional<double>>> values) {
  for (const auto& [name, value] : values)
    if (value && !std::isfinite(*value)) throw UsageError(std::string(name) + " must be a finite number");
}

void require_positive(std::initializer_list<std::pair<const char*, std::optional<double>>> values) {
  for (const auto& [name, value] : values)
    if (value && !(*value > 0.0))
      throw UsageError(std::string(name) + " must be positive, got " + format_shortest(*value));
}

ProgressCallback progress_bar(bool quiet) {
  if (quiet || ::isatty(STDERR_FILENO) == 0) return {};
  struct State {
    std::mutex mutex;
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    int last_percent = -1;
  };
  auto state = std::make_shared<State>();
  return [state](double fraction, std::string_view stage) {
    std::lock_guard lock(state->mutex);
    const auto elapsed = std::chrono::steady_clock::now() - state->start;
    if (elapsed < std::chrono::seconds(1) && fraction < 1.0) return;
    const int percent = static_cast<int>(fraction * 100.0 + 0.5);
    if (percent == state->last_percent && fraction < 1.0) return;
    state->last_percent = percent;
    constexpr int width = 30;
    const int filled = percent * width / 100;
    std::fprintf(stderr, "\r[%-*.*s] %3d%% %-30.*s", width, filled, "##############################", percent,
                 static_cast<int>(stage.size()), stage.data());
    if (fraction >= 1.0) std::fputc('\n', stderr);
    std::fflush(stderr);
  };
}

void require_output_folder(const std::string& path) {
  if (path.empty() || path == "-") return;
  if (std::filesystem::is_directory(path)) throw IoError("cannot write '" + path + "': it is a folder");
  check_output_target(path);
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent))
    throw IoError("cannot write '" + path + "': folder '" + parent.string() + "' does not exist");
  remove_stale_temporaries_beside(path);  // what killed runs left beside this output (core/atomic_file.hpp)
}

void require_report_folder(const std::filesystem::path& folder) {
  std::error_code error;
  if (std::filesystem::exists(folder, error) && !std::filesystem::is_directory(folder, error))
    throw IoError("cannot write the report to '" + folder.string() + "': it is a file, not a folder");
  std::filesystem::path existing = std::filesystem::absolute(folder, error);
  while (!existing.empty() && !std::filesystem::exists(existing, error) && existing != existing.parent_path())
    existing = existing.parent_path();
  if (!std::filesystem::is_directory(existing, error))
    throw IoError("cannot write the report to '" + folder.string() + "': '" + existing.string() + "' is not a folder");
  if (::access(existing.c_str(), W_OK) != 0)
    throw IoError("cannot write the report to '" + folder.string() + "': '" + existing.string() + "' is not writable");
  // What killed runs left: staged report folders beside it, temporaries of earlier releases inside it.
  const std::filesystem::path named = folder.has_filename() ? folder : folder.parent_path();  // "out/" is "out"
  remove_stale_temporaries(named.has_parent_path() ? named.parent_path() : std::filesystem::path("."));
  remove_stale_temporaries(folder);
}

void write_output(const std::string& path, std::string_view content) {
  if (path.empty() || path == "-") {
    std::cout << content;
    std::cout.flush();
    if (!std::cout) throw IoError("cannot write to standard output");
    return;
  }
  write_file_atomically(path, content);
}

}  // namespace imutk::cli
