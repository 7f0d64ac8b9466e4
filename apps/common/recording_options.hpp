#pragma once
// The options every command that reads a log offers for recorded-message logs (ROS bags, MCAP, ULog): which
// topic or message, which time stamps, and whether a bag folder may name files outside it.
#include <CLI/CLI.hpp>

#include <string>
#include <string_view>

#include "imutk/io/log.hpp"
#include "imutk/io/reader.hpp"

namespace imutk::cli {

struct RecordingFlags {
  std::string topic;
  std::string message;
  std::string time_source = "header";
  bool allow_outside_paths = false;
};

void add_recording_options(CLI::App& app, RecordingFlags& flags);

// Copies the flags into the read options; throws UsageError for a bad --time-source.
void apply_recording_options(const RecordingFlags& flags, io::ReadOptions& read);

// Prints the reader's note (e.g. the header stamps were all zero) as "<command>: note: ..." on standard error.
void print_recording_note(const io::ImuLog& log, std::string_view command);

}  // namespace imutk::cli
