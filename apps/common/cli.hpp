#pragma once
// What every command shares: exception-to-exit-code mapping, a progress bar, and output to a file or stdout.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "imutk/core/progress.hpp"

namespace imutk::cli {

// Parses the arguments with `app` and runs `body`; maps CLI11 errors to exit 2 and imutk::Error to its own
// exit code, printing one line "<command>: error: ..." on standard error. Returns the process exit code.
int run(CLI::App& app, int argc, char** argv, const std::function<void()>& body);

// Declares --version ("<command> <imutk version>") on `app`; every command calls it.
void add_version(CLI::App& app);

// A CLI11 validator for confidence levels: strictly between 0 and 1 (e.g. 0.683, 0.95). Every command uses it.
const CLI::Validator& confidence_level();

// Checks every output path with require_output_folder before any work; "none" (an output turned off) passes.
void require_output_folders(std::initializer_list<std::string> paths);

// CLI11 converts "nan" and "inf" without complaint: throws UsageError "<flag> must be a finite number" for the first
// given value that is not finite (an absent optional passes).
void require_finite(std::initializer_list<std::pair<const char*, std::optional<double>>> values);

// Throws UsageError "<flag> must be positive, got <value>" for the first given value that is not above zero (an
// absent optional passes). Call it after require_finite.
void require_positive(std::initializer_list<std::pair<const char*, std::optional<double>>> values);

// A progress callback drawing a bar on standard error when it is a terminal and `quiet` is false;
// otherwise an empty callback. The bar appears only once work has taken more than a second.
ProgressCallback progress_bar(bool quiet);

// Throws IoError before any work when `path` (a file, or "-"/empty for standard output) cannot be written where
// asked: it is a folder, or its folder does not exist (commands do not create folders silently). Then removes the
// temporaries that killed runs left in that folder (remove_stale_temporaries_beside, core/atomic_file.hpp).
void require_output_folder(const std::string& path);

// Throws IoError before any work when the report folder `folder` could not be made: a file of that name exists,
// or the nearest existing ancestor is a file or not writable (report writers create the folder itself). Then removes
// the temporaries of killed runs beside the folder and in it.
void require_report_folder(const std::filesystem::path& folder);

// Writes `content` to standard output when path is "-" or empty, else atomically to the file.
void write_output(const std::string& path, std::string_view content);

}  // namespace imutk::cli
