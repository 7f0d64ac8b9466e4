#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"
#include "imutk/report/placement_report.hpp"
#include "imutk/stats/bootstrap.hpp"
#include "imutk/stats/pooled.hpp"

namespace imutk::report {
namespace {

TEST(ResultsJson, ReadsPlacementResults) {
  const auto groups = read_placement_results(
      R"json({"groups": [{"position": "A", "motor": "enabled", "label": "outer corner", "pooled_std": 0.92,
                      "pooled_std_ci": [0.85, 1.01], "n": 6},
                     {"position": "E", "motor": "disabled", "label": "near motor", "pooled_std": 0.11}]})json",
      "results.json").groups;
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].group.position, "A");
  EXPECT_DOUBLE_EQ(groups[0].angle_std.value, 0.92);
  EXPECT_NEAR(groups[0].angle_std.sigma, 0.16 / (2.0 * 1.959964), 1e-6);  // 95 % by default
  EXPECT_EQ(groups[1].angle_std.sigma, 0.0);  // no interval
  EXPECT_THROW((void)read_placement_results(R"json({"groups": [{"position": "A"}]})json", "r.json"), InputError);
}

TEST(ResultsJson, SigmaComesFromTheBootstrapIntervalWhenPresent) {
  const auto groups = read_placement_results(
      R"json({"confidence": 0.9, "groups": [{"position": "A", "pooled_std": 0.9, "pooled_std_ci": [0.89, 0.91],
                                             "pooled_std_bootstrap_ci": [0.7, 1.1]}]})json",
      "results.json").groups;
  EXPECT_NEAR(groups[0].angle_std.sigma, 0.4 / (2.0 * 1.644854), 1e-6);
}

TEST(ResultsJson, TheSchemaVersion1ThesisResultsStillRead) {
  // placement-compare on ../shared/thesis/placements.json at commit 3c538fc (test/data/schema_v1/README.md).
  const std::string path = "test/data/schema_v1/thesis_results.json";
  const PlacementResults results = read_placement_results(read_file(path), path);
  ASSERT_EQ(results.groups.size(), 6u);
  EXPECT_EQ(qualified_name(results.groups[0].group), "A");
  EXPECT_EQ(results.groups[5].group.conditions, (std::vector<GroupCondition>{{"motor", "disabled"}}));
  EXPECT_EQ(qualified_name(results.groups[5].group), "E (motor disabled)");
}

TEST(ResultsJson, AFileOfThePreviousReleaseStillReads) {
  // reports/demo/results.json as written by placement-compare --demo before schema_version existed.
  const std::string path = "test/data/previous_release/results.json";
  const PlacementResults results = read_placement_results(read_file(path), path);
  ASSERT_EQ(results.groups.size(), 6u);
  EXPECT_EQ(qualified_name(results.groups[5].group), "E (motor disabled)");
  EXPECT_EQ(qualified_name(results.groups[0].group), "A");
  EXPECT_NEAR(results.groups[0].angle_std.value, 0.9153, 5e-5);
  EXPECT_GT(results.groups[0].angle_std.sigma, 0.0);
}

// One naming rule: the placement with the conditions not at their reference level (the design's first level, or
// without a design the first group's motor state), in the design's factor order; the motor is a factor like any
// other.
TEST(ResultsJson, GroupsAreNamedByTheConditionsNotAtTheirReferenceLevel) {
  const auto study = read_placement_results(
      R"json({"design": {"factors": [{"name": "mount", "levels": ["foam", "screw"]},
                                     {"name": "motor", "levels": ["enabled", "disabled"]}]},
              "groups": [{"name": "c", "placement": "c", "conditions": {"mount": "foam", "motor": "enabled"},
                          "pooled_std": 0.5},
                         {"name": "c (motor disabled, mount screw)", "placement": "c",
                          "conditions": {"mount": "screw", "motor": "disabled"}, "pooled_std": 0.3}]})json",
      "results.json").groups;
  EXPECT_EQ(qualified_name(study[0].group), "c");
  const GroupId& second = study[1].group;
  EXPECT_EQ(second.position, "c");
  EXPECT_EQ(second.conditions, (std::vector<GroupCondition>{{"mount", "screw"}, {"motor", "disabled"}}));
  EXPECT_EQ(qualified_name(second), "c (mount screw, motor disabled)");

  const auto by_hand = read_placement_results(
      R"json({"groups": [{"position": "A", "motor": "enabled", "pooled_std": 0.9},
                         {"position": "E", "motor": "enabled", "pooled_std": 0.4},
                         {"position": "E", "motor": "disabled", "pooled_std": 0.1}]})json",
      "hand.json").groups;
  EXPECT_EQ(qualified_name(by_hand[0].group), "A");
  EXPECT_EQ(qualified_name(by_hand[1].group), "E");
  EXPECT_EQ(qualified_name(by_hand[2].group), "E (motor disabled)");
}

TEST(ResultsJson, NlohmannErrorsBecomeInputErrorsNamingTheFile) {
  for (const char* text : {R"json({"groups": [{"position": 3, "pooled_std": 1}]})json",
                           R"json({"groups": [{"position": "A", "pooled_std": 1, "pooled_std_ci": [1]}]})json",
                           R"json({"groups": {"position": "A"}})json", R"json({"groups": [], "groups": []})json",
                           R"json({"schema_version": 1.5, "groups": []})json", "[1, 2"}) {
    try {
      (void)read_placement_results(text, "bad.json");
      FAIL() << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "bad.json") << text;
    }
  }
}

// Finding 18: a negative pooled_std and a reversed interval were accepted ("acc sd -1.00").
TEST(ResultsJson, PlacementResultsWithImpossibleStdsAreInputErrors) {
  const auto problem = [](const std::string& group) -> std::string {
    try {
      (void)read_placement_results(R"({"groups": [)" + group + "]}", "results.json");
    } catch (const InputError& error) {
      EXPECT_EQ(error.file(), "results.json");
      return error.what();
    }
    return "";
  };
  EXPECT_NE(problem(R"({"position": "A", "pooled_std": -1})").find("groups[0].pooled_std' must be a positive"),
            std::string::npos);
  EXPECT_NE(problem(R"({"position": "A", "pooled_std": 0})").find("must be a positive"), std::string::npos);
  EXPECT_NE(problem(R"({"position": "A", "pooled_std": 1.5, "pooled_std_ci": [2, 1]})").find("pooled_std_ci' must be"),
            std::string::npos);
  EXPECT_EQ(problem(R"({"position": "A", "pooled_std": 1.5, "pooled_std_ci": [1, 2]})"), "");
  EXPECT_NE(problem(R"({"position": "A", "pooled_std": 1.5, "pooled_std_bootstrap_ci": [2, 1]})")
                .find("pooled_std_bootstrap_ci' must be"),
            std::string::npos);
  // A percentile bootstrap interval may lie beside the estimate (a skewed statistic, a low confidence level).
  EXPECT_EQ(problem(R"({"position": "A", "pooled_std": 1.5, "pooled_std_bootstrap_ci": [1.51, 1.6]})"), "");
}

// Which interval gives R_measure's sigma: replicate a placement group many times (6 recordings of autocorrelated
// angle noise, AR(1) with phi = 0.99 as a slowly wandering accelerometer angle, 4000 samples each) and compare the
// spread of the pooled std over replications with the 1-sigma each interval implies. The chi-squared interval
// counts 24 000 independent samples and is several times too narrow; the bootstrap over recordings is close.
TEST(ResultsJson, BootstrapSigmaMatchesTheSpreadOfPooledStdAndChiSquaredDoesNot) {
  constexpr int replications = 300, recordings = 6, samples = 4000;
  constexpr double phi = 0.99, confidence = 0.95, z = 1.959963985;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> pooled, chi_squared_sigma, bootstrap_sigma;
  stats::BootstrapOptions bootstrap;
  bootstrap.resamples = 500;
  for (int r = 0; r < replications; ++r) {
    std::vector<double> stds;
    std::vector<std::size_t> counts(recordings, samples);
    for (int k = 0; k < recordings; ++k) {
      double x = normal(rng) / std::sqrt(1.0 - phi * phi), sum = 0.0, squares = 0.0;
      std::vector<double> series(samples);
      for (double& v : series) {
        x = phi * x + normal(rng);
        v = x;
        sum += v;
      }
      const double mean = sum / samples;
      for (const double v : series) squares += (v - mean) * (v - mean);
      stds.push_back(std::sqrt(squares / (samples - 1)));
    }
    const stats::PooledStd p = stats::pooled_std(stds, counts, confidence);
    pooled.push_back(p.value);
    chi_squared_sigma.push_back((p.ci.hi - p.ci.lo) / (2 * z));
    bootstrap.seed = static_cast<std::uint64_t>(r + 1);
    const stats::Interval b = stats::bootstrap_interval(
        recordings,
        [&](std::span<const std::size_t> indices) {
          double squares = 0.0;
          for (const std::size_t i : indices) squares += stds[i] * stds[i];
          return std::sqrt(squares / static_cast<double>(indices.size()));
        },
        bootstrap);
    bootstrap_sigma.push_back((b.hi - b.lo) / (2 * z));
  }
  const auto mean_of = [](const std::vector<double>& v) {
    double s = 0.0;
    for (const double x : v) s += x;
    return s / static_cast<double>(v.size());
  };
  const double m = mean_of(pooled);
  double squares = 0.0;
  for (const double x : pooled) squares += (x - m) * (x - m);
  const double observed = std::sqrt(squares / (replications - 1));
  RecordProperty("observed_sigma", std::to_string(observed));
  RecordProperty("chi_squared_sigma", std::to_string(mean_of(chi_squared_sigma)));
  RecordProperty("bootstrap_sigma", std::to_string(mean_of(bootstrap_sigma)));
  EXPECT_LT(mean_of(chi_squared_sigma), observed / 3.0) << "chi-squared " << mean_of(chi_squared_sigma)
                                                        << " vs observed " << observed;
  EXPECT_GT(mean_of(bootstrap_sigma), 0.6 * observed) << "bootstrap " << mean_of(bootstrap_sigma);
  EXPECT_LT(mean_of(bootstrap_sigma), 1.4 * observed) << "bootstrap " << mean_of(bootstrap_sigma);
}

}  // namespace
}  // namespace imutk::report
