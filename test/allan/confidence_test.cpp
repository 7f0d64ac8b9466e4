// Noise identification, edf and bounds against Stable32 1.60 on PHASE.DAT, and their properties.
#include "imutk/allan/confidence.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "imutk/allan/estimators.hpp"
#include "imutk/allan/phase.hpp"
#include "imutk/core/error.hpp"
#include "imutk/synth/flicker.hpp"
#include "reference_data.hpp"
#include "sanitized_build.hpp"
#include "shared_data.hpp"

namespace imutk::allan {
namespace {

struct TableCase {
  const char* file;
  Deviation deviation;
  bool bounds;  // the all-tau tables print no bounds (0)
};

constexpr TableCase tables[] = {
    {"phase_dat_adev_octave.txt", Deviation::adev, true},    {"phase_dat_oadev_octave.txt", Deviation::oadev, true},
    {"phase_dat_mdev_octave.txt", Deviation::mdev, true},    {"phase_dat_hdev_octave.txt", Deviation::hdev, true},
    {"phase_dat_ohdev_octave.txt", Deviation::ohdev, true},  {"phase_dat_tdev_octave.txt", Deviation::tdev, true},
    {"phase_dat_totdev_octave.txt", Deviation::totdev, true}, {"phase_dat_adev.txt", Deviation::adev, false},
    {"phase_dat_oadev.txt", Deviation::oadev, false},        {"phase_dat_mdev.txt", Deviation::mdev, false},
};

// Every Alpha of every table, every Min/Max Sigma of the octave tables, n and sigma, through compute().
TEST(Confidence, ReproducesStable32AlphaAndBoundsOnPhaseDat) {
  IMUTK_REQUIRE_SHARED(folder, "reference/stable32/phasedat");
  const std::vector<double> x = test::read_phase_dat(folder / "PHASE.DAT");
  std::size_t alphas = 0;
  std::size_t bounds = 0;
  double worst_bound = 0.0;
  for (const auto& table : tables) {
    SCOPED_TRACE(table.file);
    const auto rows = test::read_stable32_table(folder / table.file);
    std::vector<long> factors;
    for (const auto& row : rows) factors.push_back(row.m);
    const AllanCurve curve =
        compute(x, 1.0, DataType::angle, table.deviation, factors, {0.683, true, NoiseIdRule::stable32});
    ASSERT_EQ(curve.points.size(), rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto& row = rows[i];
      const auto& point = curve.points[i];
      EXPECT_EQ(point.m, row.m);
      EXPECT_EQ(point.n, row.n) << "m = " << row.m;
      EXPECT_EQ(point.alpha, row.alpha) << "m = " << row.m;
      ++alphas;
      EXPECT_NEAR(point.dev / row.dev, 1.0, 1e-4) << "m = " << row.m;
      if (!table.bounds) continue;
      EXPECT_NEAR(point.lo / row.lo, 1.0, 1e-3) << "m = " << row.m << " lo " << point.lo << " vs " << row.lo;
      EXPECT_NEAR(point.hi / row.hi, 1.0, 1e-3) << "m = " << row.m << " hi " << point.hi << " vs " << row.hi;
      worst_bound = std::max({worst_bound, std::abs(point.lo / row.lo - 1.0), std::abs(point.hi / row.hi - 1.0)});
      bounds += 2;
    }
  }
  EXPECT_EQ(alphas, 7u * 8u + 1u + 125u + 139u + 139u);
  EXPECT_EQ(bounds, 2u * (7u * 8u + 1u));
  RecordProperty("worst_bound_relative", test::scientific(worst_bound));
}

// Chi-squared quantiles from printed tables: chi2(0.025; 10) = 3.247, chi2(0.975; 10) = 20.483.
TEST(Confidence, ChiSquaredBoundsUseTheQuantiles) {
  const Interval b = chi_squared_bounds(1.0, 10.0, 0.95);
  EXPECT_NEAR(b.lo, std::sqrt(10.0 / 20.483), 1e-4);
  EXPECT_NEAR(b.hi, std::sqrt(10.0 / 3.247), 1e-4);
  const Interval tight = chi_squared_bounds(2.0, 1e6, 0.683);
  EXPECT_NEAR(tight.lo, 2.0, 2e-3);
  EXPECT_NEAR(tight.hi, 2.0, 2e-3);
  EXPECT_THROW((void)chi_squared_bounds(1.0, 10.0, 1.0), UsageError);
  EXPECT_THROW((void)chi_squared_bounds(1.0, 0.0, 0.683), ComputationError);
}

// The edf is continuous where Greenhall-Riley switch from the exact sum to the table approximation (J = 100),
// and for white FM OADEV it approaches the classic large-N value (SP 1065).
TEST(Confidence, GreenhallEdfIsContinuousAcrossItsBranches) {
  for (const int alpha : {2, 1, 0, -1, -2}) {
    for (const bool modified : {false, true}) {
      SCOPED_TRACE("alpha " + std::to_string(alpha) + (modified ? " modified" : ""));
      // d = 2, S = m: J = min(M, 3m); the branch changes where 3m crosses 100 (m = 33 -> 34).
      const double below = greenhall_edf(alpha, 2, 33, 100000, modified, true);
      const double above = greenhall_edf(alpha, 2, 34, 100000, modified, true);
      EXPECT_GT(below, above);
      EXPECT_NEAR(above / below, 33.0 / 34.0, 0.03);
    }
  }
  EXPECT_THROW((void)greenhall_edf(-3, 2, 4, 1000, false, true), UsageError);
  EXPECT_THROW((void)greenhall_edf(3, 2, 4, 1000, false, true), UsageError);
  EXPECT_NO_THROW((void)greenhall_edf(-4, 3, 4, 1000, false, true));
}

TEST(Confidence, TotalDeviationEdfFollowsSp1065Table) {
  EXPECT_DOUBLE_EQ(totdev_edf(0, 1, 1001), 1.5 * 1000);
  EXPECT_DOUBLE_EQ(totdev_edf(-1, 10, 1001), 1.17 * 100 - 0.22);
  EXPECT_DOUBLE_EQ(totdev_edf(-2, 100, 1001), 0.93 * 10 - 0.36);
  EXPECT_DOUBLE_EQ(totdev_edf(2, 8, 1001), totdev_edf(0, 8, 1001));
}

std::vector<double> white(std::size_t n, unsigned seed) {
  std::mt19937_64 engine(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> v(n);
  for (auto& x : v) x = noise(engine);
  return v;
}

std::vector<double> cumulative(std::vector<double> v) {
  for (std::size_t i = 1; i < v.size(); ++i) v[i] += v[i - 1];
  return v;
}

TEST(Confidence, Lag1IdentifiesThePowerLawsOfSyntheticNoise) {
  const auto w = white(40000, 21);
  const auto white_rate_phase = rate_to_phase(w, 1.0);              // white FM
  const auto walk_rate_phase = rate_to_phase(cumulative(w), 1.0);   // random-walk FM
  for (const long m : {1L, 4L, 32L}) {
    SCOPED_TRACE("m = " + std::to_string(m));
    EXPECT_EQ(lag1_noise_id(white_rate_phase, m, DataType::rate, 2).alpha, 0);
    EXPECT_EQ(lag1_noise_id(white_rate_phase, m, DataType::angle, 2).alpha, 0);
    EXPECT_EQ(lag1_noise_id(walk_rate_phase, m, DataType::rate, 2).alpha, -2);
    EXPECT_EQ(lag1_noise_id(walk_rate_phase, m, DataType::angle, 2).alpha, -2);
    EXPECT_EQ(lag1_noise_id(w, m, DataType::angle, 2).alpha, 2);  // white angle noise: white PM
  }
  const auto id = lag1_noise_id(white_rate_phase, 1, DataType::rate, 2);
  EXPECT_EQ(id.method, NoiseMethod::lag1_autocorrelation);
  EXPECT_NEAR(id.p, 0.0, 0.1);
}

// The B1 machinery on long series, where B1 is sharp; n is the non-overlapping term count (averages - 1), as for
// ADEV. (Short series are what identify_noise hands it; Stable32's choices there are checked on PHASE.DAT.)
TEST(Confidence, B1IdentifiesWhiteFmRandomWalkFmAndWhitePm) {
  const auto w = white(40000, 22);
  const auto white_phase = rate_to_phase(w, 1.0);
  const auto walk_phase = rate_to_phase(cumulative(w), 1.0);
  const long m = 10;
  const long terms = 40000 / m - 1;
  EXPECT_EQ(b1_noise_id(white_phase, m, terms, -2).alpha, 0);
  EXPECT_EQ(b1_noise_id(walk_phase, m, terms, -2).alpha, -2);
  EXPECT_EQ(b1_noise_id(w, m, terms, -2).alpha, 2);  // white angle noise is white PM, told apart by R(n)
  EXPECT_EQ(b1_noise_id(white_phase, m, terms, -2).method, NoiseMethod::b1_ratio);
}

TEST(Confidence, SwitchOverFollowsTheNumberOfAverages) {
  const auto phase = rate_to_phase(white(1000, 23), 1.0);
  for (const NoiseIdRule rule : {NoiseIdRule::stable32, NoiseIdRule::monotone}) {
    SCOPED_TRACE(to_string(rule));
    auto method = [&](Deviation deviation, long m, long terms, std::optional<int> previous) {
      return identify_noise(phase, DataType::angle, deviation, m, terms, previous, rule, {}).method;
    };
    EXPECT_EQ(method(Deviation::oadev, 33, 934, {}), NoiseMethod::lag1_autocorrelation);  // 30 averages
    EXPECT_EQ(method(Deviation::oadev, 34, 932, {}), NoiseMethod::b1_ratio);
    EXPECT_EQ(method(Deviation::oadev, 125, 751, {}), NoiseMethod::b1_ratio);  // 8 averages
    const auto carried = identify_noise(phase, DataType::angle, Deviation::oadev, 126, 749, -1, rule, {});
    EXPECT_EQ(carried.method, NoiseMethod::carried);
    EXPECT_EQ(carried.alpha, -1);
    EXPECT_EQ(method(Deviation::oadev, 126, 749, {}), NoiseMethod::white_fm_default);
    // The non-overlapping estimators need 10 averages for B1.
    EXPECT_EQ(method(Deviation::adev, 100, 9, {}), NoiseMethod::b1_ratio);
    EXPECT_EQ(method(Deviation::adev, 101, 8, 1), NoiseMethod::carried);
  }
}

// Rate data y = white + random walk, N = 2^16, OADEV at octave factors and at 10 averages.
struct CoverageCase {
  const char* name;
  double white, walk;  // per-sample sigma of the white part and of the walk's steps
};

std::vector<double> white_plus_walk(const CoverageCase& c, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<double> y(n);
  double walk = 0.0;
  for (auto& v : y) {
    walk += c.walk * g(rng);
    v = c.white * g(rng) + walk;
  }
  return y;
}

// Exact OADEV expectation of that sampled process: white sigma^2 / m; a walk of unit steps (2 m^2 + 1) / (6 m).
double true_oadev(const CoverageCase& c, double m) {
  return std::sqrt(c.white * c.white / m + c.walk * c.walk * (2.0 * m * m + 1.0) / (6.0 * m));
}

// The coverage studies: rate logs of 2^16 samples, OADEV at octave factors up to 4096 and at 6553 (10 averages),
// coverage read at m = 2048, 4096, 6553 (32, 16, 10 averages) over 150 seeds from 5000.
constexpr std::size_t kCoverageSamples = std::size_t{1} << 16;
// 150 seeds in Release; 40 under the sanitizers (the band below widens with the count, to 7.4 %).
constexpr int kCoverageSeeds = test::sanitized_build ? 40 : 150;
// Stable32's rule is only recorded, not asserted: the sanitizer build leaves it out.
std::vector<NoiseIdRule> studied_rules() {
  if (test::sanitized_build) return {NoiseIdRule::monotone};
  return {NoiseIdRule::monotone, NoiseIdRule::stable32};
}
constexpr double kNominal = 0.683;
constexpr std::size_t kChecked[3] = {11, 12, 13};
const double kCoverageBand = 3.0 * std::sqrt(kNominal * (1.0 - kNominal) / kCoverageSeeds);

std::vector<long> coverage_factors() {
  std::vector<long> factors;
  for (long m = 1; m <= 4096; m *= 2) factors.push_back(m);
  factors.push_back(6553);
  return factors;
}

// For each checked factor, the fraction of logs whose interval holds truth(point index); check_curve sees every
// curve first (a fatal failure there ends the study).
std::array<double, 3> coverage(const std::function<std::vector<double>(std::uint64_t)>& make_log,
                               const std::function<double(std::size_t)>& truth, NoiseIdRule rule,
                               const std::function<void(const AllanCurve&)>& check_curve) {
  const std::vector<long> factors = coverage_factors();
  int covered[3] = {0, 0, 0};
  for (int seed = 0; seed < kCoverageSeeds; ++seed) {
    const AllanCurve curve = compute(make_log(5000 + static_cast<std::uint64_t>(seed)), 1.0, DataType::rate,
                                     Deviation::oadev, factors, {kNominal, true, rule});
    check_curve(curve);
    if (::testing::Test::HasFatalFailure()) return {};
    for (int k = 0; k < 3; ++k) {
      const AllanPoint& p = curve.points[kChecked[k]];
      const double t = truth(kChecked[k]);
      covered[k] += p.lo <= t && t <= p.hi;
    }
  }
  std::array<double, 3> fractions{};
  for (int k = 0; k < 3; ++k) fractions[k] = static_cast<double>(covered[k]) / kCoverageSeeds;
  return fractions;
}

void record_coverage(const std::string& name, NoiseIdRule rule, const std::array<double, 3>& fractions) {
  const std::vector<long> factors = coverage_factors();
  for (int k = 0; k < 3; ++k) {
    ::testing::Test::RecordProperty(name + " " + to_string(rule) + " m=" + std::to_string(factors[kChecked[k]]),
                                    std::to_string(fractions[k]));
  }
}

// Calibration of the bounds where they are least reliable, 32, 16 and 10 averages (lag-1 at its minimum and
// the B1 range): over 150 seeds the 68.3 % interval must hold the true deviation 68.3 % of the time, within three
// binomial standard errors (3.8 % each). Stable32's rule is recorded beside it: at these averages it reads white FM
// as phase noise and random walk as flicker or white FM.
TEST(Confidence, MonotoneRuleBoundsCoverTheTrueDeviation) {
  const CoverageCase cases[] = {{"white FM", 1.0, 0.0},
                                {"random-walk FM", 0.0, 1.0},
                                {"white to random walk at m = 2^11", 1.0, std::sqrt(3.0) / 2048.0}};
  const std::vector<long> factors = coverage_factors();
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const auto make_log = [&](std::uint64_t seed) { return white_plus_walk(c, kCoverageSamples, seed); };
    const auto truth = [&](std::size_t i) { return true_oadev(c, static_cast<double>(factors[i])); };
    for (const NoiseIdRule rule : studied_rules()) {
      const auto check_curve = [&](const AllanCurve& curve) {
        ASSERT_EQ(curve.points.size(), factors.size());
        if (rule != NoiseIdRule::monotone) return;
        std::optional<int> reliable;  // the alpha at the last tau with 100 or more averages
        for (const AllanPoint& p : curve.points) {
          if (static_cast<long>(kCoverageSamples) / p.m >= monotone_below_averages) {
            reliable = p.alpha;
          } else {
            ASSERT_TRUE(reliable.has_value());
            ASSERT_LE(p.alpha, *reliable) << "m = " << p.m;
          }
        }
      };
      const std::array<double, 3> fractions = coverage(make_log, truth, rule, check_curve);
      if (HasFatalFailure()) return;
      record_coverage(c.name, rule, fractions);
      if (rule != NoiseIdRule::monotone) continue;
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(fractions[k], kNominal, kCoverageBand) << "m = " << factors[kChecked[k]];
    }
  }
}

// Flicker FM (bias instability), whose exact Allan variance the sum-of-Markov generator does not give: the truth
// is the mean Allan variance of 300 other logs (standard error about 1 % in deviation). The lag-1 method reads
// flicker FM between -1 and -2 at these averages, and the monotone rule caps at the last reliable reading, so its
// bounds err wide at 32 averages (measured: 0.83, 0.70, 0.69 at 32, 16, 10 averages; Stable32's rule 0.77, 0.64,
// 0.60, recorded beside). Asserted for the monotone rule: not too narrow, and not so wide that they say nothing.
TEST(Confidence, MonotoneRuleBoundsOnFlickerFmAreNotTooNarrow) {
  const std::vector<long> factors = coverage_factors();
  const synth::FlickerBand band = synth::default_flicker_band(1.0, kCoverageSamples);
  auto flicker_log = [&](std::uint64_t seed) {
    std::vector<double> y(kCoverageSamples, 0.0);
    synth::add_flicker(y, 1.0, 1.0, seed, band);
    return y;
  };
  std::vector<double> truth(factors.size(), 0.0);
  const int truth_logs = test::sanitized_build ? 100 : 300;  // standard error of the truth ~1 % (1.7 % sanitized)
  for (int s = 0; s < truth_logs; ++s) {
    const AllanCurve c = compute(flicker_log(100000 + static_cast<std::uint64_t>(s)), 1.0, DataType::rate,
                                 Deviation::oadev, factors, {0.683, false, NoiseIdRule::monotone});
    for (std::size_t i = 0; i < factors.size(); ++i) truth[i] += c.points[i].dev * c.points[i].dev / truth_logs;
  }
  const auto true_deviation = [&](std::size_t i) { return std::sqrt(truth[i]); };
  for (const NoiseIdRule rule : studied_rules()) {
    const std::array<double, 3> fractions = coverage(flicker_log, true_deviation, rule, [](const AllanCurve&) {});
    record_coverage("flicker FM", rule, fractions);
    if (rule != NoiseIdRule::monotone) continue;
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(fractions[k], kNominal - kCoverageBand) << "m = " << factors[kChecked[k]];
      EXPECT_LT(fractions[k], 0.95) << "m = " << factors[kChecked[k]];
    }
  }
}

// Barnes' B1 statistic has its expectation at the number of averages it is computed from. Stable32 compares it at
// the estimator's term count, far larger for OADEV, where random walk then always reads as a whiter noise. With no
// earlier reading to lean on (no ceiling), B1 alone on pure random-walk FM at 16 averages:
TEST(Confidence, B1AtTheNumberOfAveragesFindsRandomWalkThatTheTermCountMisses) {
  const CoverageCase walk{"random-walk FM", 0.0, 1.0};
  const std::size_t n = std::size_t{1} << 14;
  const long m = 1024;  // 16 averages
  int found[2] = {0, 0};
  const int seeds = 60;
  for (int seed = 0; seed < seeds; ++seed) {
    const auto phase = rate_to_phase(white_plus_walk(walk, n, 9000 + static_cast<std::uint64_t>(seed)), 1.0);
    const long terms = static_cast<long>(phase.size()) - 2 * m;  // OADEV's n at m
    for (const NoiseIdRule rule : {NoiseIdRule::monotone, NoiseIdRule::stable32}) {
      const NoiseIdentification id = identify_noise(phase, DataType::rate, Deviation::oadev, m, terms, {}, rule, {});
      EXPECT_EQ(id.method, NoiseMethod::b1_ratio);
      found[rule == NoiseIdRule::monotone ? 0 : 1] += id.alpha == -2;
    }
  }
  RecordProperty("random walk found, averages / term count", std::to_string(found[0]) + " / " + std::to_string(found[1]));
  EXPECT_GE(found[0], seeds / 4);
  EXPECT_LE(found[1], seeds / 20);
}

// A sensor's low-pass filter correlates neighbouring samples: white rate noise through a 4-sample moving average
// reads as random walk at the first taus, then as white FM. With many averages left the monotone rule lets alpha
// rise back, as Stable32's does.
TEST(Confidence, MonotoneRuleLetsAlphaRiseWhereManyAveragesRemain) {
  const auto w = white(1 << 16, 24);
  std::vector<double> filtered(w.size() - 3);
  for (std::size_t k = 0; k < filtered.size(); ++k) filtered[k] = (w[k] + w[k + 1] + w[k + 2] + w[k + 3]) / 4.0;
  const std::vector<long> factors{1, 2, 4, 8, 16, 32, 64, 128};
  for (const NoiseIdRule rule : {NoiseIdRule::monotone, NoiseIdRule::stable32}) {
    SCOPED_TRACE(to_string(rule));
    const AllanCurve curve = compute(filtered, 1.0, DataType::rate, Deviation::oadev, factors, {0.683, true, rule});
    EXPECT_LT(curve.points.front().alpha, 0);
    EXPECT_EQ(curve.points[6].alpha, 0);  // m = 64: 1024 averages of white FM
    EXPECT_EQ(curve.points[7].alpha, 0);
  }
}

}  // namespace
}  // namespace imutk::allan
