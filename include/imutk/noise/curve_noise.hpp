#pragma once
// The noise analysis of a set of deviation curves, as allan-variance --fit runs it: every ADEV/OADEV curve is
// analysed (the IEEE 952 model is the Allan variance), the other deviations are passed over; then the table, the
// figure and the Kalibr / VINS files of the analysed ones.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "imutk/allan/batch.hpp"
#include "imutk/allan/deviation.hpp"
#include "imutk/noise/analysis.hpp"

namespace imutk::noise {

// The sample stage (analyse_samples) of every channel, on all cores, in order. A command runs it before the
// deviations consume the samples (allan::compute_all's consuming form), so that nothing keeps a copy of them for
// the fit (issue 25). Exceptions as analyse_samples, the first channel's in order.
[[nodiscard]] std::vector<SampleNoise> channel_sample_noise(std::span<const allan::ChannelInput> channels,
                                                            const ChannelNoiseOptions& options);

// One entry per curve, in order: the analysis of an adev/oadev curve, nullopt for the other deviations. A curve
// whose channel is among `from_samples` (by name) gets its spectrum and lines (and GMWM) from there. On all cores;
// exceptions as analyse(), the first curve's in order.
[[nodiscard]] std::vector<std::optional<ChannelNoise>> curve_noise(const std::vector<allan::AllanCurve>& curves,
                                                                   const ChannelNoiseOptions& options,
                                                                   std::span<const SampleNoise> from_samples);

// Both stages: the samples of `channels` (by name) are read for the curves of their channel.
[[nodiscard]] std::vector<std::optional<ChannelNoise>> curve_noise(const std::vector<allan::AllanCurve>& curves,
                                                                   const ChannelNoiseOptions& options,
                                                                   std::span<const allan::ChannelInput> channels = {});

// format_table of the analysed curves after a blank line; empty when none was analysed.
[[nodiscard]] std::string curve_noise_table(const std::vector<std::optional<ChannelNoise>>& analyses);

// The files made from the analysed curves; an empty path is not written.
struct CurveNoiseFiles {
  std::string plot;    // figure of the deviations, fits and terms (.svg, .png, .pdf)
  std::string kalibr;  // Kalibr imu.yaml
  std::string vins;    // VINS-Mono yaml
  std::string rostopic = "/imu0";  // written to the Kalibr file
  bool accept_poor_fit = false;    // write the yaml files from poor fits too (they say so beside each value)
};

// The GMWM's wavelet-variance figure beside the plot: fig.svg -> fig-wavelet.svg.
[[nodiscard]] std::filesystem::path wavelet_figure_path(const std::filesystem::path& plot);

// Writes the figure (and, for GMWM analyses, the wavelet-variance figure at wavelet_figure_path) and the yaml files asked for from the curves that have an analysis (analyses as curve_noise
// returns them); `rate_hz` is the log's, for Kalibr's update_rate. The densities are found before anything is written, so
// a refusal (kalibr_densities: a poor fit, a channel of unknown units) leaves no file. Throws as figure::save,
// kalibr_densities and write_kalibr_yaml.
void write_curve_noise_files(const CurveNoiseFiles& files, const std::vector<allan::AllanCurve>& curves,
                             const std::vector<std::optional<ChannelNoise>>& analyses, double rate_hz);

}  // namespace imutk::noise
