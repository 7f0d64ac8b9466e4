#include "shared_data.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

namespace imutk::test {

std::filesystem::path project_root() { return std::filesystem::current_path(); }

std::optional<std::filesystem::path> shared_path(const std::string& relative) {
  auto path = project_root().parent_path() / "shared" / relative;
  if (std::filesystem::exists(path)) return path;
  return std::nullopt;
}

bool running_in_ci() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

std::filesystem::path binary_dir() {
  const char* build = std::getenv("IMUTK_BUILD_DIR");
  return std::filesystem::path(build != nullptr ? build : "build") / "bin";
}

namespace {
std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}
}  // namespace

CommandResult run_command(const std::string& command_line) {
  TempDir capture;
  const auto out = capture / "out";
  const auto err = capture / "err";
  const std::string full = "(" + command_line + ") >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(full.c_str());
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return {code, slurp(out), slurp(err)};
}

std::string shell_quote(const std::filesystem::path& path) {
  std::string quoted = "'";
  for (const char ch : path.string()) quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return quoted + "'";
}

TempDir::TempDir() {
  std::random_device seed;
  const auto base = std::filesystem::temp_directory_path();
  for (;;) {
    path_ = base / ("imutk-test-" + std::to_string(::getpid()) + "-" + std::to_string(seed()));
    if (std::filesystem::create_directory(path_)) break;
  }
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

}  // namespace imutk::test
