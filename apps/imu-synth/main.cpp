// imu-synth: writes a synthetic IMU log with known noise terms as CSV (time + one column per channel).
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "imutk/core/error.hpp"
#include "imutk/io/writer.hpp"
#include "imutk/synth/channel_spec.hpp"
#include "imutk/synth/generator.hpp"

namespace {

struct Options {
  std::string output;
  double rate_hz = 200.0;
  std::string duration = "1h";
  std::uint64_t seed = 1;
  std::vector<std::string> channels;
  std::string preset;
  int decimals = -1;
  bool no_time = false;
  bool quiet = false;
};

imutk::synth::LogSpec log_spec(const Options& options) {
  imutk::synth::LogSpec spec;
  spec.rate_hz = options.rate_hz;
  spec.duration_s = imutk::synth::parse_duration(options.duration);
  spec.seed = options.seed;
  spec.with_time = !options.no_time;
  spec.decimals = options.decimals;
  if (!options.preset.empty()) spec.channels = imutk::synth::preset_channels(options.preset);
  for (const auto& text : options.channels) {
    auto channel = imutk::synth::parse_channel_spec(text);
    // A --channel named like a preset channel replaces it.
    const auto same = std::find_if(spec.channels.begin(), spec.channels.end(),
                                   [&](const auto& other) { return other.name == channel.name; });
    if (same != spec.channels.end() && !options.preset.empty()) *same = std::move(channel);
    else spec.channels.push_back(std::move(channel));
  }
  if (spec.channels.empty()) throw imutk::UsageError("give at least one --channel or a --preset");
  return spec;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Writes a synthetic IMU log with known noise terms (IEEE 952 model) as CSV.\n"
               "Example: imu-synth --preset mpu6050-6axis --duration 12h --rate 200 -o log.csv\n"
               "         imu-synth --channel gx:white=0.005,flicker=0.002,rw=1e-4,bias=0.1,units=deg/s -o gx.csv",
               "imu-synth"};
  Options options;
  app.add_option("-o,--output", options.output, "output CSV file, written atomically ('-': standard output)")
      ->required();
  app.add_option("--rate", options.rate_hz, "sample rate [Hz]")->capture_default_str();
  app.add_option("--duration", options.duration, "log length: seconds, or with a unit: 10s, 30min, 12h, 2d")
      ->capture_default_str();
  app.add_option("--seed", options.seed, "random seed (same seed, same log)")->capture_default_str();
  app.add_option("--channel", options.channels,
                 "NAME:key=value,... (repeatable); keys units, bias, white|N [u*sqrt(s)], flicker|B [u], "
                 "rw|K [u/sqrt(s)], quant|Q [u*s], ramp|R [u/s], gm_sigma [u], gm_tau [s], gm2_sigma [u], gm2_tau [s] (a second Markov process), white_bw [Hz] (first-order low-pass on the white noise), lsb [u]")
      ->take_all();
  std::string presets;
  for (const auto& name : imutk::synth::preset_names()) presets += (presets.empty() ? "" : ", ") + name;
  app.add_option("--preset", options.preset, "a predefined channel set (" + presets + "), before any --channel");
  app.add_option("--decimals", options.decimals,
                 "round every value to this many decimal places (default: exact round-trip digits)");
  app.add_flag("--no-time", options.no_time, "leave out the time column");
  app.add_flag("-q,--quiet", options.quiet, "no progress display");
  imutk::cli::add_version(app);

  return imutk::cli::run(app, argc, argv, [&] {
    const auto spec = log_spec(options);
    imutk::synth::validate(spec);
    imutk::cli::require_output_folder(options.output);
    const auto progress = imutk::cli::progress_bar(options.quiet);
    const auto log = imutk::synth::generate(spec, [&](double fraction, std::string_view) {
      imutk::report_progress(progress, 0.5 * fraction, "generating");
    });
    imutk::io::WriteOptions write;
    write.with_time = spec.with_time;
    write.progress = [&](double fraction, std::string_view) {
      imutk::report_progress(progress, 0.5 + 0.5 * fraction, "writing");
    };
    if (options.output == "-") {
      imutk::io::write_csv(log, std::cout, write);
      std::cout.flush();
      if (!std::cout) throw imutk::IoError("cannot write to standard output");
    } else {
      imutk::io::write_csv(log, options.output, write);
    }
  });
}
