#include "imutk/allan/taus.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

#include "imutk/core/error.hpp"
#include "imutk/core/number_format.hpp"

namespace imutk::allan {
namespace {

constexpr const char* accepted = "octave, decade, all, log:N or a list of taus in seconds t1,t2,...";

double parse_tau(std::string_view text, std::string_view spec) {
  double value = 0.0;
  const auto* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end)
    throw UsageError("tau specification '" + std::string(spec) + "': '" + std::string(text) +
                     "' is not a number; expected " + accepted);
  if (!(value > 0.0) || !std::isfinite(value))
    throw UsageError("tau specification '" + std::string(spec) + "': tau " + std::string(text) +
                     " s must be positive and finite");
  return value;
}

}  // namespace

TauGrid TauGrid::parse(std::string_view spec) {
  TauGrid grid;
  grid.spec_ = std::string(spec);
  if (spec == "octave") {
    grid.kind_ = Kind::octave;
  } else if (spec == "decade") {
    grid.kind_ = Kind::decade;
  } else if (spec == "all") {
    grid.kind_ = Kind::all;
  } else if (spec.starts_with("log:")) {
    const std::string_view count = spec.substr(4);
    int value = 0;
    const auto [ptr, ec] = std::from_chars(count.data(), count.data() + count.size(), value);
    if (count.empty() || ec != std::errc() || ptr != count.data() + count.size() || value < 1 || value > 1000)
      throw UsageError("tau specification '" + grid.spec_ + "': log:N needs an integer N from 1 to 1000");
    grid.kind_ = Kind::log;
    grid.per_decade_ = value;
  } else {
    if (spec.empty()) throw UsageError(std::string("empty tau specification; expected ") + accepted);
    grid.kind_ = Kind::explicit_taus;
    std::size_t start = 0;
    while (start <= spec.size()) {
      const std::size_t comma = std::min(spec.find(',', start), spec.size());
      grid.taus_s_.push_back(parse_tau(spec.substr(start, comma - start), spec));
      start = comma + 1;
    }
  }
  return grid;
}

std::vector<long> TauGrid::factors(double rate_hz, long max_factor, std::size_t samples) const {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz))
    throw UsageError("sample rate must be positive and finite, got " + format_number(rate_hz, digits::tau) + " Hz");
  std::vector<long> result;
  switch (kind_) {
    case Kind::octave:
      for (long m = 1; m <= max_factor; m *= 2) result.push_back(m);
      break;
    case Kind::decade:
      for (long decade = 1; decade <= max_factor; decade *= 10)
        for (const long step : {1L, 2L, 4L})
          if (decade * step <= max_factor) result.push_back(decade * step);
      break;
    case Kind::all:
      if (samples > all_taus_sample_limit)
        throw UsageError("--taus all is quadratic in the log length and refused above " +
                         std::to_string(all_taus_sample_limit) + " samples (this log has " + std::to_string(samples) +
                         "); use log:N, e.g. log:100");
      for (long m = 1; m <= max_factor; ++m) result.push_back(m);
      break;
    case Kind::log:
      for (int k = 0;; ++k) {
        const double value = std::round(std::pow(10.0, static_cast<double>(k) / per_decade_));
        if (value > static_cast<double>(max_factor)) break;
        const long m = static_cast<long>(value);
        if (result.empty() || result.back() != m) result.push_back(m);
      }
      break;
    case Kind::explicit_taus:
      for (const double tau : taus_s_) {
        const double exact = tau * rate_hz;
        const double rounded = std::round(exact);
        if (rounded < 1.0 || std::abs(exact - rounded) > 1e-6 * rounded)
          throw UsageError(
              "tau " + format_number(tau, digits::tau) + " s is not a positive multiple of the sample interval " +
              format_number(1.0 / rate_hz, digits::tau) + " s (rate " + format_number(rate_hz, digits::tau) + " Hz)");
        if (rounded > static_cast<double>(max_factor))
          throw UsageError("tau " + format_number(tau, digits::tau) + " s needs averaging factor " +
                           format_number(rounded, digits::tau) + ", above the largest computable, " +
                           std::to_string(max_factor) + " (tau " +
                           format_number(static_cast<double>(max_factor) / rate_hz, digits::tau) + " s)");
        result.push_back(static_cast<long>(rounded));
      }
      std::sort(result.begin(), result.end());
      result.erase(std::unique(result.begin(), result.end()), result.end());
      break;
  }
  return result;
}

std::vector<long> averaging_factors(std::string_view spec, double rate_hz, long max_factor, std::size_t samples) {
  return TauGrid::parse(spec).factors(rate_hz, max_factor, samples);
}

}  // namespace imutk::allan
