#pragma once
// Locating ../shared (the read-only reference material beside the project) from tests.
// Absent folder: the test skips with a message, except under CI=true, where it fails.
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>

namespace imutk::test {

// The project root: tests run with it as working directory (see imutk_add_test).
std::filesystem::path project_root();

// ../shared/<relative> if it exists, else std::nullopt.
std::optional<std::filesystem::path> shared_path(const std::string& relative);

// True when running under CI (environment CI=true), where shared data must be present.
bool running_in_ci();

// Directory of built commands (bin/ in the build tree), from IMUTK_BUILD_DIR.
std::filesystem::path binary_dir();

// Runs a shell command line, capturing standard output and standard error; returns the exit code.
struct CommandResult {
  int exit_code;
  std::string out;
  std::string err;
};
CommandResult run_command(const std::string& command_line);

// `path` as one single-quoted shell word for run_command (embedded single quotes escaped).
std::string shell_quote(const std::filesystem::path& path);

// A fresh temporary folder removed at destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }
  [[nodiscard]] std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

}  // namespace imutk::test

// Resolves ../shared/<relative> into `var`, or skips (fails under CI) naming what is missing.
#define IMUTK_REQUIRE_SHARED(var, relative)                                                       \
  const auto var##_optional = ::imutk::test::shared_path(relative);                               \
  if (!var##_optional) {                                                                          \
    if (::imutk::test::running_in_ci()) FAIL() << "../shared/" << (relative) << " is missing in CI"; \
    GTEST_SKIP() << "../shared/" << (relative) << " not found beside the project; skipping";      \
  }                                                                                               \
  const std::filesystem::path var = *var##_optional
