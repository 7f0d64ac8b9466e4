#include "finish.hpp"

#include <algorithm>
#include <cmath>

#include "imutk/core/error.hpp"
#include "imutk/core/number_format.hpp"
#include "imutk/io/timing.hpp"
#include "timing_blocks.hpp"

namespace imutk::io::detail {
namespace {

// A located error: "file:line: problem" for text, "file: sample k: problem" when there are no lines.
[[noreturn]] void fail_at(const std::string& source, const SampleLine& line_of_sample, std::size_t sample,
                          const std::string& problem) {
  const std::size_t line = line_of_sample ? line_of_sample(sample) : 0;
  if (line > 0) throw InputError(source, line, 0, problem);
  throw InputError(source, 0, 0, "sample " + std::to_string(sample + 1) + ": " + problem);
}

void check_rate(const std::string& source, double derived_hz, double given_hz, double median_step_s) {
  if (std::abs(given_hz - derived_hz) > 0.01 * derived_hz)
    throw InputError(source, 0, 0,
                     "the rate given (" + format_number(given_hz) +
                         " Hz) disagrees with the time column (median step " + format_number(median_step_s) +
                         " s, i.e. " + format_number(derived_hz) +
                         " Hz) by more than 1 %; fix the rate, the time unit, or choose no time column");
}

// The first break, or with keep_gaps the first non-increasing step (gaps are then no error).
[[noreturn]] void fail_on_break(const DecodedLog& log, const TimingReport& timing, const SampleLine& line_of_sample,
                                bool keep_gaps) {
  const std::size_t i =
      keep_gaps ? first_non_increasing(log.time_s) : first_break(log.time_s, timing.median_step_s);
  const double before = log.time_s.at(i), after = log.time_s.at(i + 1);
  const double step = after - before;
  std::string problem;
  if (!(step > 0.0)) {
    problem = std::string(step == 0.0 ? "duplicate timestamp" : "time goes backwards") + ": " + format_number(after) +
              " s after " + format_number(before) + " s";
  } else {
    // As a double: a step of 1e300 s is about 1e303 missing samples, beyond every integer type.
    problem = "gap in the time column: step of " + format_number(step) + " s (about " +
              format_number(std::round(step / timing.median_step_s) - 1.0) + " missing samples at the median step " +
              format_number(timing.median_step_s) + " s)";
  }
  problem += "; the log has " + std::to_string(timing.gaps) + " gap(s) and " + std::to_string(timing.non_increasing) +
             " non-increasing step(s); its longest continuous segment has " + std::to_string(timing.segment_samples) +
             " samples";
  fail_at(log.source, line_of_sample, i + 1, problem);
}

void keep_segment(DecodedLog& log, std::size_t first, std::size_t count) {
  const auto cut = [&](std::vector<double>& values) {
    if (first > 0) std::copy(values.begin() + static_cast<std::ptrdiff_t>(first),
                             values.begin() + static_cast<std::ptrdiff_t>(first + count), values.begin());
    values.resize(count);
  };
  for (auto& channel : log.channels) cut(channel.samples);
  log.time_s.keep(first, count);
}

// Beyond these rates the deviations' taus (1 / rate and its multiples) overflow or underflow when squared, and
// every result would be printed as null.
void check_rate_range(const DecodedLog& log, double rate_hz) {
  if (rate_hz != 0.0 && !(rate_hz >= min_rate_hz && rate_hz <= max_rate_hz))
    throw InputError(log.source, 0, 0,
                     "sample rate " + format_number(rate_hz) + " Hz is outside the supported " +
                         format_number(min_rate_hz) + " .. " + format_number(max_rate_hz) +
                         " Hz; give the time unit (or --rate) that the log uses");
}

}  // namespace

void validate_options(const ReadOptions& options) {
  if (options.rate_hz && !(*options.rate_hz >= min_rate_hz && *options.rate_hz <= max_rate_hz))
    throw UsageError("the rate must be a number of Hz from " + format_number(min_rate_hz) + " to " +
                     format_number(max_rate_hz) + ", not " + format_number(*options.rate_hz));
  const auto check_scale = [](double scale, const std::string& what) {
    if (!std::isfinite(scale) || scale == 0.0) throw UsageError("the scale" + what + " must be finite and non-zero");
  };
  if (options.scale) check_scale(*options.scale, "");
  for (const auto& [name, scale] : options.channel_scale) check_scale(scale, " of " + name);
}

double scale_for(const ReadOptions& options, const std::string& channel) {
  if (const auto found = options.channel_scale.find(channel); found != options.channel_scale.end())
    return found->second;
  return options.scale.value_or(1.0);
}

// Per-channel units override the rest; each name must be a channel read.
void apply_channel_units(std::vector<Channel>& channels, const ReadOptions& options) {
  for (const auto& entry : options.channel_units) {
    const std::string& name = entry.first;  // a named variable, not a binding: clang 14 cannot capture bindings
    const auto found = std::find_if(channels.begin(), channels.end(), [&](const Channel& c) { return c.name == name; });
    if (found == channels.end()) {
      std::string names;
      for (const Channel& c : channels) names += (names.empty() ? "" : ", ") + c.name;
      throw UsageError("--units: column '" + name + "' is not among the channels read (" + names + ")");
    }
    found->units = entry.second;
  }
}

ImuLog finish_log(DecodedLog decoded, const ReadOptions& options, const SampleLine& line_of_sample) {
  apply_channel_units(decoded.channels, options);
  ImuLog log;
  log.source = decoded.source;
  const std::size_t n = decoded.channels.empty() ? 0 : decoded.channels.front().samples.size();
  bool cut = false;
  if (!decoded.time_s.empty()) {
    log.timing = analyse_timing(decoded.time_s);
    const double time_of_segment =
        decoded.time_s.at(std::min(log.timing.segment_first_sample, decoded.time_s.size() - 1));
    if (n >= 2) {
      if (!(log.timing.median_step_s > 0.0))
        fail_at(decoded.source, line_of_sample, first_break(decoded.time_s, 0.0) + 1,
                "the time column does not increase (median step " + format_number(log.timing.median_step_s) + " s)");
      const double derived_hz = 1.0 / log.timing.median_step_s;
      if (options.rate_hz) check_rate(decoded.source, derived_hz, *options.rate_hz, log.timing.median_step_s);
      log.rate_hz = options.rate_hz.value_or(derived_hz);
      if (log.timing.gaps > 0 || log.timing.non_increasing > 0) {
        if (options.accept_gaps) {
          keep_segment(decoded, log.timing.segment_first_sample, log.timing.segment_samples);
          decoded.time_origin_s += time_of_segment;
          cut = true;
        } else if (options.keep_gaps && log.timing.non_increasing == 0) {
          for (const Gap& gap : log.timing.gap_list) log.breaks.push_back(gap.sample);
        } else {
          fail_on_break(decoded, log.timing, line_of_sample, options.keep_gaps);
        }
      }
    } else {
      log.rate_hz = options.rate_hz.value_or(0.0);
    }
  } else {
    log.timing.segment_samples = n;
    log.rate_hz = options.rate_hz.value_or(0.0);
  }

  const std::size_t kept = decoded.channels.empty() ? 0 : decoded.channels.front().samples.size();
  const std::size_t needed = std::max<std::size_t>(options.min_samples, 1);
  if (kept < needed)
    throw InputError(decoded.source, 0, 0,
                     (cut ? "the longest continuous segment has only " : "only ") + std::to_string(kept) +
                         " samples; at least " + std::to_string(needed) + " are needed");

  check_rate_range(decoded, log.rate_hz);
  if (!decoded.time_s.empty()) {
    log.has_times = true;
    log.first_time_s = decoded.time_origin_s + decoded.time_s.at(0);
    log.last_time_s = decoded.time_origin_s + decoded.time_s.at(decoded.time_s.size() - 1);
  }
  if (options.keep_time) log.time_s = decoded.time_s.release();
  log.channels = std::move(decoded.channels);
  log.skipped_columns = std::move(decoded.skipped_columns);
  return log;
}

}  // namespace imutk::io::detail
