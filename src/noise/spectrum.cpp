#include "imutk/noise/spectrum.hpp"

#include <fftw3.h>

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cctype>
#include <cmath>
#include <mutex>
#include <new>
#include <numbers>

#include "imutk/core/error.hpp"
#include "imutk/core/key_table.hpp"

namespace imutk::noise {
namespace {

constexpr std::size_t smallest_segment = minimum_spectrum_samples, largest_segment = 16384;
constexpr int lobe = 2;       // Hann main lobe half-width in bins
constexpr int peak_span = 4;  // a line's peak is the largest bin over +-peak_span
constexpr double bands_per_decade = 20.0;
constexpr double adjacent_bin_correlation = 0.25;

std::size_t default_segment(std::size_t samples) {
  std::size_t segment = smallest_segment;
  while (segment * 2 <= samples / 8 && segment * 2 <= largest_segment) segment *= 2;
  return segment;
}

std::vector<double> hann(std::size_t length) {
  std::vector<double> w(length);
  for (std::size_t t = 0; t < length; ++t)
    w[t] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(t) / static_cast<double>(length));
  return w;
}

// Percival & Walden eq. 292b for half-overlapping segments (only neighbours overlap).
double welch_edf(const std::vector<double>& window, int segments) {
  const std::size_t shift = window.size() / 2;
  double energy = 0.0, overlap = 0.0;
  for (std::size_t t = 0; t < window.size(); ++t) {
    energy += window[t] * window[t];
    if (t + shift < window.size()) overlap += window[t] * window[t + shift];
  }
  const double rho = overlap / energy, k = segments;
  return 2.0 * k / (1.0 + 2.0 * (1.0 - 1.0 / k) * rho * rho);
}

// FFTW's planner is not thread-safe (channels are analysed in parallel); executing a plan is. FFTW_ESTIMATE
// chooses the plan without timing, so the same input gives the same spectrum on every run.
class RealTransform {
 public:
  explicit RealTransform(std::size_t length)
      : in_(fftw_alloc_real(length)), out_(fftw_alloc_complex(length / 2 + 1)) {
    if (!in_ || !out_) throw std::bad_alloc();
    const std::lock_guard<std::mutex> lock(planner_mutex());
    plan_ = fftw_plan_dft_r2c_1d(static_cast<int>(length), in_, out_, FFTW_ESTIMATE);
    if (!plan_) throw ComputationError("spectrum: FFTW could not plan a transform of " + std::to_string(length));
  }
  ~RealTransform() {
    {
      const std::lock_guard<std::mutex> lock(planner_mutex());
      if (plan_) fftw_destroy_plan(plan_);
    }
    fftw_free(out_);
    fftw_free(in_);
  }
  RealTransform(const RealTransform&) = delete;
  RealTransform& operator=(const RealTransform&) = delete;
  [[nodiscard]] double* input() { return in_; }
  [[nodiscard]] const fftw_complex* execute() {
    fftw_execute(plan_);
    return out_;
  }

 private:
  static std::mutex& planner_mutex() {
    static std::mutex mutex;
    return mutex;
  }
  double* in_;
  fftw_complex* out_;
  fftw_plan plan_ = nullptr;
};

// Averaged periodogram of bins 1 .. segment/2 [u^2/Hz]; sets the spectrum's segment count. A real-input transform
// (FFTW r2c) with one plan and one buffer for all segments.
std::vector<double> averaged_periodogram(std::span<const double> samples, double rate_hz, std::size_t segment,
                                         const std::vector<double>& window, int& segments) {
  double energy = 0.0;
  for (double w : window) energy += w * w;
  RealTransform fft(segment);
  double* buffer = fft.input();
  std::vector<double> sum(segment / 2, 0.0);
  segments = 0;
  for (std::size_t start = 0; start + segment <= samples.size(); start += segment / 2) {
    const double* x = samples.data() + start;
    double mean = 0.0;
    for (std::size_t t = 0; t < segment; ++t) mean += x[t];
    mean /= static_cast<double>(segment);
    for (std::size_t t = 0; t < segment; ++t) buffer[t] = (x[t] - mean) * window[t];
    const fftw_complex* out = fft.execute();
    for (std::size_t k = 1; k <= segment / 2; ++k) sum[k - 1] += out[k][0] * out[k][0] + out[k][1] * out[k][1];
    ++segments;
  }
  // One-sided: twice the two-sided density, except at the Nyquist bin, which has no mirror.
  for (std::size_t k = 0; k < sum.size(); ++k)
    sum[k] *= (k + 1 == segment / 2 ? 1.0 : 2.0) / (rate_hz * energy * segments);
  return sum;
}

// Running median over +-half bins, shrunk symmetrically at the edges; 0 where fewer than `least` bins each side.
// Where the window has its full width it slides: a sorted copy loses the bin that leaves and takes the one that
// enters (O(half) per bin instead of a selection over the whole window).
std::vector<double> local_floor(const std::vector<double>& psd, int half, int least, double median_of_unit) {
  const int n = static_cast<int>(psd.size());
  std::vector<double> floor(psd.size(), 0.0), window;
  auto at = [&](int k) { return psd[static_cast<std::size_t>(k)]; };
  for (int k = 0; k < n; ++k) {
    const int h = std::min({half, k, n - 1 - k});
    if (h < least) continue;
    if (h == half && !window.empty()) {  // slide the sorted full window by one bin
      window.erase(std::lower_bound(window.begin(), window.end(), at(k - half - 1)));
      window.insert(std::upper_bound(window.begin(), window.end(), at(k + half)), at(k + half));
    } else {
      window.assign(psd.begin() + (k - h), psd.begin() + (k + h + 1));
      std::sort(window.begin(), window.end());
      if (h < half) {
        floor[static_cast<std::size_t>(k)] = window[static_cast<std::size_t>(h)] / median_of_unit;
        window.clear();
        continue;
      }
    }
    floor[static_cast<std::size_t>(k)] = window[static_cast<std::size_t>(half)] / median_of_unit;
  }
  return floor;
}

std::vector<SpectralLine> find_lines(const Spectrum& s, const SpectrumOptions& options, int& tested) {
  const boost::math::chi_squared chi2(s.edf);
  const int n = static_cast<int>(s.psd.size());
  tested = 0;
  for (double f : s.floor) tested += f > 0.0;
  std::vector<SpectralLine> lines;
  if (tested == 0) return lines;
  const double level = options.false_alarm / tested;
  const double threshold = boost::math::quantile(boost::math::complement(chi2, level)) / s.edf;
  for (int k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (!(s.floor[i] > 0.0) || s.psd[i] < threshold * s.floor[i]) continue;
    bool peak = true;
    for (int j = std::max(0, k - peak_span); j <= std::min(n - 1, k + peak_span) && peak; ++j)
      peak = j == k || s.psd[static_cast<std::size_t>(j)] < s.psd[i] || (s.psd[static_cast<std::size_t>(j)] == s.psd[i] && j > k);
    if (!peak) continue;
    SpectralLine line;
    line.ratio = s.psd[i] / s.floor[i];
    line.p_value = std::min(1.0, tested * boost::math::cdf(boost::math::complement(chi2, line.ratio * s.edf)));
    double weighted = 0.0;
    for (int j = std::max(0, k - lobe); j <= std::min(n - 1, k + lobe); ++j) {
      const auto b = static_cast<std::size_t>(j);
      const double excess = std::max(0.0, s.psd[b] - s.floor[i]);
      line.power += excess * s.resolution_hz;
      weighted += excess * s.frequency[b];
    }
    line.frequency = weighted / (line.power / s.resolution_hz);
    line.amplitude = std::sqrt(2.0 * line.power);
    lines.push_back(line);
  }
  std::sort(lines.begin(), lines.end(), [](const SpectralLine& a, const SpectralLine& b) { return a.ratio > b.ratio; });
  if (lines.size() > static_cast<std::size_t>(options.max_lines)) lines.resize(static_cast<std::size_t>(options.max_lines));
  return lines;
}

std::vector<Spectrum::Band> bands(const Spectrum& s) {
  const double alpha = 1.0 - s.confidence;
  std::vector<Spectrum::Band> out;
  const double step = std::pow(10.0, 1.0 / bands_per_decade);
  std::size_t first = 0;
  while (first < s.psd.size()) {
    std::size_t last = first + 1;
    while (last < s.psd.size() && s.frequency[last] < s.frequency[first] * step) ++last;
    Spectrum::Band band;
    band.bins = static_cast<int>(last - first);
    const double b = band.bins;
    double sum = 0.0;
    for (std::size_t k = first; k < last; ++k) sum += s.psd[k];
    band.psd = sum / b;
    band.frequency = std::sqrt(s.frequency[first] * s.frequency[last - 1]);
    band.edf = s.edf * b / (1.0 + 2.0 * adjacent_bin_correlation * (b - 1.0) / b);
    const boost::math::chi_squared chi2(band.edf);
    band.lo = band.psd * band.edf / boost::math::quantile(chi2, 1.0 - alpha / 2.0);
    band.hi = band.psd * band.edf / boost::math::quantile(chi2, alpha / 2.0);
    out.push_back(band);
    first = last;
  }
  return out;
}

void validate(double rate_hz, const SpectrumOptions& options) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) throw UsageError("spectrum: the sample rate must be positive");
  if (options.segment != 0 && (options.segment < smallest_segment || (options.segment & (options.segment - 1)) != 0))
    throw UsageError("spectrum: the segment length must be a power of two of at least 64");
  if (!(options.confidence > 0.0 && options.confidence < 1.0)) throw UsageError("spectrum: confidence must be in (0, 1)");
  if (!(options.false_alarm > 0.0 && options.false_alarm < 1.0))
    throw UsageError("spectrum: the false-alarm probability must be in (0, 1)");
  if (options.min_floor_half_width < 1 || options.floor_half_width < options.min_floor_half_width)
    throw UsageError("spectrum: floor half-widths must satisfy 1 <= min <= half width");
  if (options.max_lines < 0) throw UsageError("spectrum: max_lines must not be negative");
}

}  // namespace

Spectrum welch_spectrum(std::span<const double> samples, double rate_hz, const std::string& units,
                        const SpectrumOptions& options) {
  validate(rate_hz, options);
  if (samples.size() < smallest_segment)
    throw InputError("spectrum: " + std::to_string(samples.size()) + " samples, at least 64 are needed");
  Spectrum s;
  // "(m/s^2)^2/Hz": a compound unit is squared whole.
  const bool simple = std::all_of(units.begin(), units.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)); });
  s.units = (simple ? units : "(" + units + ")") + "^2/Hz";
  s.rate_hz = rate_hz;
  s.confidence = options.confidence;
  s.false_alarm = options.false_alarm;
  s.segment = options.segment != 0 ? std::min(options.segment, std::max(smallest_segment, samples.size()))
                                   : default_segment(samples.size());
  while (s.segment > samples.size()) s.segment /= 2;
  const std::vector<double> window = hann(s.segment);
  s.psd = averaged_periodogram(samples, rate_hz, s.segment, window, s.segments);
  s.edf = welch_edf(window, s.segments);
  s.resolution_hz = rate_hz / static_cast<double>(s.segment);
  const boost::math::chi_squared chi2(s.edf);
  const double alpha = 1.0 - options.confidence;
  const double lower = s.edf / boost::math::quantile(chi2, 1.0 - alpha / 2.0);
  const double upper = s.edf / boost::math::quantile(chi2, alpha / 2.0);
  for (std::size_t k = 0; k < s.psd.size(); ++k) {
    s.frequency.push_back(static_cast<double>(k + 1) * s.resolution_hz);
    s.lo.push_back(s.psd[k] * lower);
    s.hi.push_back(s.psd[k] * upper);
  }
  s.floor = local_floor(s.psd, options.floor_half_width, options.min_floor_half_width,
                        boost::math::median(chi2) / s.edf);
  s.lines = find_lines(s, options, s.bins_tested);
  s.view = bands(s);
  return s;
}

nlohmann::json to_json(const Spectrum& s) {
  using json_keys::keyed_sorted;
  nlohmann::json frequency = nlohmann::json::array(), psd = nlohmann::json::array(), lo = nlohmann::json::array(),
                 hi = nlohmann::json::array(), edf = nlohmann::json::array();
  for (const Spectrum::Band& b : s.view) {
    frequency.push_back(b.frequency);
    psd.push_back(b.psd);
    lo.push_back(b.lo);
    hi.push_back(b.hi);
    edf.push_back(b.edf);
  }
  nlohmann::json lines = nlohmann::json::array();
  for (const SpectralLine& l : s.lines)
    lines.push_back(keyed_sorted<spectrum_keys::line>({{"frequency", l.frequency},
                                                       {"amplitude", l.amplitude},
                                                       {"power", l.power},
                                                       {"ratio", l.ratio},
                                                       {"p_value", l.p_value}}));
  return keyed_sorted<spectrum_keys::spectrum>(
      {{"units", s.units},
       {"rate_hz", s.rate_hz},
       {"segment", s.segment},
       {"segments", s.segments},
       {"edf", s.edf},
       {"confidence", s.confidence},
       {"resolution_hz", s.resolution_hz},
       {"false_alarm", s.false_alarm},
       {"bins_tested", s.bins_tested},
       {"bands", keyed_sorted<spectrum_keys::bands>(
                     {{"frequency", frequency}, {"psd", psd}, {"lo", lo}, {"hi", hi}, {"edf", edf}})},
       {"lines", lines}});
}

}  // namespace imutk::noise
