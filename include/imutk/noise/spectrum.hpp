#pragma once
// The spectral view of one channel (issue 19): Welch's averaged periodogram with its chi-squared confidence band,
// and the narrow lines (periodic disturbances) that stand out of the local floor.
//  - PSD: one-sided, in u^2/Hz, from segments of `segment` samples overlapping by half, each mean-removed and
//    Hann-windowed, |FFT|^2 scaled by 1 / (rate * sum w^2) (P. D. Welch, IEEE Trans. Audio Electroacoust. 15, 1967).
//    A sinusoid of amplitude A then has A^2/2 of power in its main lobe (+-2 bins), whatever its phase.
//  - Band: an averaged periodogram is S chi2_nu / nu with nu = 2 K / (1 + 2 sum_{m>=1} (1 - m/K) rho(m)^2), rho(m) the
//    window's overlap correlation at m segment shifts (Percival & Walden, Spectral Analysis for Physical
//    Applications, 1993, eq. 292b; 0.167 for Hann at half overlap, nu ~ 1.89 K). The band is
//    [P nu / chi2_nu(1 - a/2), P nu / chi2_nu(a/2)] at confidence 1 - a.
//  - Local floor: the running median over +-floor_half_width bins divided by the median of chi2_nu / nu, which is
//    the unbiased floor of a smooth spectrum (the median of a monotone run is its middle value, so slopes do not
//    bias it) and ignores a line's few bins. At the edges the window shrinks symmetrically; bins whose window is
//    narrower than min_floor_half_width are not tested (lines below that many bins above 0 Hz are not looked for).
//  - Lines: a bin whose PSD is a local maximum over +-4 bins (the Hann main lobe and its first sidelobes) and whose
//    ratio to the floor has a chi-squared tail probability p below false_alarm / (bins tested) (Bonferroni: the
//    chance of one or more false lines in a channel of pure noise is at most false_alarm). Its power is the excess
//    over the floor summed over +-2 bins times the bin width, its amplitude sqrt(2 power), its frequency the
//    excess-weighted centroid of those bins.
//  - View: for the JSON, the table and the figure the bins are averaged into bands about 20 per decade wide (each
//    band's edf nu b / (1 + 2 c (b - 1) / b) for b bins whose neighbours correlate c = 1/4, the squared overlap of
//    adjacent Hann bins), so the file stays small; the lines keep the full resolution.
#include <array>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace imutk::noise {

inline constexpr std::size_t minimum_spectrum_samples = 64;

struct SpectrumOptions {
  std::size_t segment = 0;        // samples per segment (a power of two); 0: the largest power of two <= n/8,
                                  // at most 16384 (0.006 Hz bins at 100 Hz) and at least 64
  double confidence = 0.95;       // two-sided level of the PSD band
  double false_alarm = 0.01;      // chance of any false line per channel
  int floor_half_width = 32;      // bins on each side for the local floor
  int min_floor_half_width = 8;
  int max_lines = 8;              // the strongest ones are kept
};

struct SpectralLine {
  double frequency = 0.0;   // [Hz]
  double amplitude = 0.0;   // of the sinusoid [u], sqrt(2 power)
  double power = 0.0;       // excess over the floor in the main lobe [u^2]
  double ratio = 0.0;       // peak PSD / local floor
  double p_value = 0.0;     // Bonferroni-corrected tail probability of that ratio under the floor alone
};

struct Spectrum {
  std::string units;                  // "u^2/Hz", "(m/s^2)^2/Hz"
  double rate_hz = 0.0;
  std::size_t segment = 0;            // samples per segment
  int segments = 0;                   // averaged
  double edf = 0.0;                   // nu of each bin
  double confidence = 0.95;
  double resolution_hz = 0.0;         // bin width rate / segment
  std::vector<double> frequency;      // [Hz], bins 1 .. segment/2 (0 Hz is left out: the mean is removed)
  std::vector<double> psd, lo, hi;    // [u^2/Hz]
  std::vector<double> floor;          // local floor [u^2/Hz]; 0 where it was not estimated
  std::vector<SpectralLine> lines;    // strongest first
  struct Band {
    double frequency = 0.0;           // geometric centre of its bins [Hz]
    double psd = 0.0, lo = 0.0, hi = 0.0, edf = 0.0;
    int bins = 0;
  };
  std::vector<Band> view;             // the bands, ascending
  int bins_tested = 0;
  double false_alarm = 0.0;
};

// Throws UsageError for a non-positive rate or bad options; InputError when there are fewer than 64 samples.
[[nodiscard]] Spectrum welch_spectrum(std::span<const double> samples, double rate_hz, const std::string& units,
                                      const SpectrumOptions& options = {});

// {"units", "rate_hz", "segment", "segments", "edf", "confidence", "resolution_hz", "false_alarm", "bins_tested",
//  "bands": {"frequency": [...], "psd": [...], "lo": [...], "hi": [...], "edf": [...]},
//  "lines": [{"frequency", "amplitude", "power", "ratio", "p_value"}]}   (written for readers, not read back)
[[nodiscard]] nlohmann::json to_json(const Spectrum& spectrum);
// Its keys, one table per object (core/key_table.hpp), which read_fit_file accepts.
namespace spectrum_keys {
using namespace std::string_view_literals;
inline constexpr std::array spectrum{"units"sv,       "rate_hz"sv,    "segment"sv,       "segments"sv,
                                     "edf"sv,         "confidence"sv, "resolution_hz"sv, "false_alarm"sv,
                                     "bins_tested"sv, "bands"sv,      "lines"sv};
inline constexpr std::array bands{"frequency"sv, "psd"sv, "lo"sv, "hi"sv, "edf"sv};
inline constexpr std::array line{"frequency"sv, "amplitude"sv, "power"sv, "ratio"sv, "p_value"sv};
}  // namespace spectrum_keys

}  // namespace imutk::noise
