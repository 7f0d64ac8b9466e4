// Welch PSD, its band and the line detector against generated logs with known white noise and sinusoids.
#include "imutk/noise/spectrum.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "imutk/core/error.hpp"
#include "imutk/synth/generator.hpp"

namespace imutk::noise {
namespace {

std::vector<double> channel(double white, double sine, double sine_hz, double seconds, std::uint64_t seed,
                            double rate = 100.0, double bandwidth = 0.0) {
  synth::ChannelSpec c;
  c.white = white;
  c.sine = sine;
  c.sine_hz = sine_hz;
  c.white_bandwidth_hz = bandwidth;
  return synth::generate_channel(c, rate, static_cast<std::size_t>(seconds * rate), seed, 0);
}

// White noise of density N has the one-sided PSD 2 N^2 (AVAR N^2 / tau = h0 / (2 tau)); the 95 % band of each bin
// holds it in about 95 % of the bins.
TEST(Spectrum, WhiteNoiseLevelAndBandCoverage) {
  const double n = 0.01;
  const Spectrum s = welch_spectrum(channel(n, 0.0, 0.0, 2000.0, 3), 100.0, "deg/s");
  ASSERT_GT(s.segments, 10);
  double mean = 0.0;
  int inside = 0;
  for (std::size_t k = 0; k < s.psd.size(); ++k) {
    mean += s.psd[k];
    inside += s.lo[k] <= 2 * n * n && 2 * n * n <= s.hi[k];
  }
  mean /= static_cast<double>(s.psd.size());
  EXPECT_NEAR(mean / (2 * n * n), 1.0, 0.02);
  const double coverage = static_cast<double>(inside) / static_cast<double>(s.psd.size());
  EXPECT_NEAR(coverage, 0.95, 0.02);
  EXPECT_EQ(s.units, "(deg/s)^2/Hz");
  // The bands' bounds hold the truth as often.
  int bands_inside = 0;
  for (const Spectrum::Band& b : s.view) bands_inside += b.lo <= 2 * n * n && 2 * n * n <= b.hi;
  EXPECT_GE(static_cast<double>(bands_inside) / static_cast<double>(s.view.size()), 0.85);
}

// The false-alarm control: pure (and low-passed) noise gives a false line in at most about 1 % of channels.
TEST(Spectrum, NoLinesInNoise) {
  int false_lines = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    false_lines += static_cast<int>(welch_spectrum(channel(0.01, 0.0, 0.0, 1000.0, seed), 100.0, "u").lines.size());
    false_lines +=
        static_cast<int>(welch_spectrum(channel(0.01, 0.0, 0.0, 1000.0, seed, 100.0, 5.0), 100.0, "u").lines.size());
  }
  EXPECT_LE(false_lines, 3);  // 80 channels at 1 %: 0.8 expected; 3 or more has probability under 5 %
}

// A sinusoid 70x the floor (the accelerometer line) is found at its frequency with its amplitude.
TEST(Spectrum, FindsLineWithAmplitude) {
  const double n = 0.01, f0 = 0.56;
  // PSD of the line in its peak bin ~ A^2/2 / (1.5 df) (Hann's equivalent noise bandwidth); 70x 2 N^2.
  const double df = 100.0 / 16384.0;
  const double amplitude = std::sqrt(70.0 * 2 * n * n * 1.5 * df * 2.0);
  const Spectrum s = welch_spectrum(channel(n, amplitude, f0, 10000.0, 5), 100.0, "u");
  ASSERT_EQ(s.lines.size(), 1u);
  EXPECT_NEAR(s.lines[0].frequency, f0, s.resolution_hz / 2);
  EXPECT_NEAR(s.lines[0].amplitude / amplitude, 1.0, 0.1);
  EXPECT_GT(s.lines[0].ratio, 20.0);
  EXPECT_LT(s.lines[0].p_value, 1e-6);
}

TEST(Spectrum, TwoLinesStrongestFirst) {
  std::vector<double> y = channel(0.01, 0.02, 3.1, 2000.0, 7);
  const std::vector<double> second = channel(0.0, 0.05, 12.5, 2000.0, 8);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] += second[i];
  const Spectrum s = welch_spectrum(y, 100.0, "u");
  ASSERT_EQ(s.lines.size(), 2u);
  EXPECT_NEAR(s.lines[0].frequency, 12.5, s.resolution_hz);
  EXPECT_NEAR(s.lines[1].frequency, 3.1, s.resolution_hz);
  EXPECT_NEAR(s.lines[0].amplitude / 0.05, 1.0, 0.05);
  EXPECT_NEAR(s.lines[1].amplitude / 0.02, 1.0, 0.1);
}

TEST(Spectrum, RefusesWhatItCannotDo) {
  EXPECT_THROW((void)welch_spectrum(std::vector<double>(63, 1.0), 100.0, "u"), InputError);
  EXPECT_THROW((void)welch_spectrum(std::vector<double>(1000, 1.0), 0.0, "u"), UsageError);
  SpectrumOptions odd;
  odd.segment = 100;
  EXPECT_THROW((void)welch_spectrum(std::vector<double>(1000, 1.0), 100.0, "u", odd), UsageError);
  // A constant has no spectrum above 0 Hz and no lines.
  const Spectrum flat = welch_spectrum(std::vector<double>(1000, 2.5), 100.0, "u");
  EXPECT_TRUE(flat.lines.empty());
  for (double p : flat.psd) EXPECT_EQ(p, 0.0);
}

}  // namespace
}  // namespace imutk::noise
