#pragma once
// Typed errors thrown by the library. Commands map them to exit codes and one line on standard error;
// the library itself never prints or exits.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace imutk {

// Process exit codes shared by every command.
enum class ExitCode : int {
  ok = 0,
  failure = 1,     // a computation did not succeed (solver failure, fit that cannot run)
  usage = 2,       // bad options or arguments
  bad_input = 3,   // the input data is malformed or unusable
  io = 4,          // a file could not be opened, read or written
};

// The message with control characters (NUL, newlines, escapes) shown as \xNN, so user text quoted in an error can
// neither cut it short nor spread it over several lines or drive the terminal.
[[nodiscard]] std::string printable(const std::string& text);

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(printable(message)) {}
  [[nodiscard]] virtual ExitCode exit_code() const noexcept { return ExitCode::failure; }
};

// Wrong or inconsistent options given to a library call or a command.
class UsageError : public Error {
 public:
  using Error::Error;
  [[nodiscard]] ExitCode exit_code() const noexcept override { return ExitCode::usage; }
};

// Malformed input data. Carries where it was found; line and column are 1-based, 0 when not applicable.
class InputError : public Error {
 public:
  InputError(std::string file, std::size_t line, std::size_t column, const std::string& problem);
  explicit InputError(const std::string& problem) : InputError("", 0, 0, problem) {}
  [[nodiscard]] ExitCode exit_code() const noexcept override { return ExitCode::bad_input; }
  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  [[nodiscard]] std::size_t line() const noexcept { return line_; }
  [[nodiscard]] std::size_t column() const noexcept { return column_; }
  [[nodiscard]] const std::string& problem() const noexcept { return problem_; }

 private:
  std::string file_;
  std::size_t line_;
  std::size_t column_;
  std::string problem_;
};

// A file that cannot be opened, read, written or renamed.
class IoError : public Error {
 public:
  using Error::Error;
  [[nodiscard]] ExitCode exit_code() const noexcept override { return ExitCode::io; }
};

// A numerical computation that failed (solver did not converge, singular system); the message says which.
class ComputationError : public Error {
 public:
  using Error::Error;
};

}  // namespace imutk
