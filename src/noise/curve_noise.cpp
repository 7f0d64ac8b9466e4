#include "imutk/noise/curve_noise.hpp"

#include <algorithm>
#include <exception>
#include <functional>

#include "imutk/core/parallel.hpp"
#include "imutk/figure/figure.hpp"
#include "imutk/noise/gmwm_report.hpp"
#include "imutk/noise/kalibr.hpp"
#include "imutk/noise/plot.hpp"

namespace imutk::noise {

namespace {

// body(i) for i < count on all cores; a failure is reported as the sequential loop would, the first one in order.
void parallel_in_order(std::size_t count, const std::function<void(std::size_t)>& body) {
  std::vector<std::exception_ptr> failures(count);
  parallel_for(count, [&](std::size_t i, std::size_t) {
    try {
      body(i);
    } catch (...) {
      failures[i] = std::current_exception();
    }
  });
  for (const std::exception_ptr& failure : failures)
    if (failure) std::rethrow_exception(failure);
}

bool analysed(const allan::AllanCurve& curve) {
  return curve.deviation == allan::Deviation::adev || curve.deviation == allan::Deviation::oadev;
}

}  // namespace

std::vector<SampleNoise> channel_sample_noise(std::span<const allan::ChannelInput> channels,
                                              const ChannelNoiseOptions& options) {
  // The spectra are most of a fit's time; one channel per worker.
  std::vector<SampleNoise> out(channels.size());
  parallel_in_order(channels.size(), [&](std::size_t c) {
    const allan::ChannelInput& channel = channels[c];
    out[c] = analyse_samples(channel.samples, channel.rate_hz, channel.type, channel.name, channel.units.text(),
                             options, channel.breaks);
  });
  return out;
}

std::vector<std::optional<ChannelNoise>> curve_noise(const std::vector<allan::AllanCurve>& curves,
                                                     const ChannelNoiseOptions& options,
                                                     std::span<const SampleNoise> from_samples) {
  std::vector<std::optional<ChannelNoise>> out(curves.size());
  parallel_in_order(curves.size(), [&](std::size_t i) {
    const allan::AllanCurve& curve = curves[i];
    if (!analysed(curve)) return;
    SampleNoise mine;
    for (const SampleNoise& channel : from_samples)
      if (channel.channel == curve.channel) mine = channel;
    out[i] = analyse(curve, options, std::move(mine));
  });
  return out;
}

std::vector<std::optional<ChannelNoise>> curve_noise(const std::vector<allan::AllanCurve>& curves,
                                                     const ChannelNoiseOptions& options,
                                                     std::span<const allan::ChannelInput> channels) {
  // Only the channels with an analysed curve are read (a channel of MDEV curves alone has no spectrum to take).
  std::vector<allan::ChannelInput> read;
  for (const allan::ChannelInput& channel : channels)
    if (std::any_of(curves.begin(), curves.end(),
                    [&](const allan::AllanCurve& c) { return analysed(c) && c.channel == channel.name; }))
      read.push_back(channel);
  return curve_noise(curves, options, channel_sample_noise(read, options));
}

std::string curve_noise_table(const std::vector<std::optional<ChannelNoise>>& analyses) {
  std::vector<ChannelNoise> present;
  for (const auto& a : analyses)
    if (a) present.push_back(*a);
  if (present.empty()) return "";
  std::string table(1, '\n');  // appended, not "\n" + ...: GCC 12's -Wrestrict misreads that here
  table += format_table(present);
  return table;
}

std::filesystem::path wavelet_figure_path(const std::filesystem::path& plot) {
  std::filesystem::path out = plot;
  out.replace_filename(plot.stem().string() + "-wavelet" + plot.extension().string());
  return out;
}

void write_curve_noise_files(const CurveNoiseFiles& files, const std::vector<allan::AllanCurve>& curves,
                             const std::vector<std::optional<ChannelNoise>>& analyses, double rate_hz) {
  std::vector<allan::AllanCurve> fitted_curves;
  std::vector<ChannelNoise> fitted;
  for (std::size_t i = 0; i < curves.size() && i < analyses.size(); ++i)
    if (analyses[i]) {
      fitted_curves.push_back(curves[i]);
      fitted.push_back(*analyses[i]);
    }
  std::optional<KalibrDensities> densities;
  if (!files.kalibr.empty() || !files.vins.empty()) densities = kalibr_densities(fitted, files.accept_poor_fit);
  if (!files.plot.empty()) figure::save(noise_figure(fitted_curves, fitted), files.plot);
  std::vector<std::string> gmwm_channels;
  std::vector<const GmwmSelection*> gmwm;
  for (const ChannelNoise& a : fitted)
    if (a.gmwm) {
      gmwm_channels.push_back(a.channel);
      gmwm.push_back(&*a.gmwm);
    }
  if (!files.plot.empty() && !gmwm.empty())
    figure::save(wavelet_variance_figure(gmwm_channels, gmwm), wavelet_figure_path(files.plot));
  if (!densities) return;
  if (!files.kalibr.empty()) write_kalibr_yaml(files.kalibr, *densities, {files.rostopic, rate_hz});
  if (!files.vins.empty()) write_vins_yaml(files.vins, *densities);
}

}  // namespace imutk::noise
