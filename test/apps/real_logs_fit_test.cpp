// The default `allan-variance --fit` on the two real logs beside the project (issue 10): reduced chi^2 <= 3, a
// "good" quality, and N within 5 % of an independent white-noise read-off: dev(tau) sqrt(tau) at the tau (with edf
// >= 100) where the curve's local slope is closest to -1/2. The values found are recorded in docs/real-logs.md.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

#include "shared_data.hpp"

namespace {

using imutk::test::run_command;

nlohmann::json default_fit(const std::string& arguments) {
  const auto r = run_command((imutk::test::binary_dir() / "allan-variance").string() + " " + arguments +
                             " --fit --format json -q");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out).at("results").at(0);
}

double white_read_off(const nlohmann::json& points) {
  double best_distance = 1e9, read = 0.0;
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    if (points[i].at("edf").get<double>() < 100.0) continue;
    const auto at = [&](std::size_t j, const char* key) { return points[j].at(key).get<double>(); };
    const double slope = std::log(at(i + 1, "dev") / at(i - 1, "dev")) / std::log(at(i + 1, "tau") / at(i - 1, "tau"));
    if (std::abs(slope + 0.5) < best_distance) {
      best_distance = std::abs(slope + 0.5);
      read = at(i, "dev") * std::sqrt(at(i, "tau"));
    }
  }
  return read;
}

void expect_good_default_fit(const nlohmann::json& result, const std::string& log) {
  const auto& fit = result.at("noise").at("fit");
  const double reduced = fit.at("reduced_chi2").get<double>();
  const double n = fit.at("N").at("value").get<double>();
  const double read = white_read_off(result.at("points"));
  std::string kept;
  for (const char* term : {"Q", "N", "B", "K", "R", "GM", "GM2", "LP"})
    if (fit.contains(term)) kept += std::string(kept.empty() ? "" : ",") + term;
  std::printf("%s: reduced chi^2 %.3f, N %.5g (read-off %.5g, ratio %.4f), terms kept %s%s%s\n", log.c_str(), reduced,
              n, read, n / read, kept.c_str(), fit.contains("tau_min_reason") ? "; " : "",
              fit.value("tau_min_reason", std::string()).c_str());
  EXPECT_LE(reduced, 3.0) << log;
  EXPECT_EQ(fit.at("quality"), "good") << log;
  EXPECT_NEAR(n / read, 1.0, 0.05) << log;
  EXPECT_TRUE(result.at("noise").contains("allan_minimum")) << log;
}

TEST(RealLogsDefaultFit, EpflGyro) {
  IMUTK_REQUIRE_SHARED(csv, "real/epfl_gyro_100hz.csv");
  expect_good_default_fit(default_fit(imutk::test::shell_quote(csv)), "epfl_gyro_100hz.csv");
}

TEST(RealLogsDefaultFit, ThesisGyroreadings) {
  IMUTK_REQUIRE_SHARED(mat, "thesis/Gyroreadings.mat");
  expect_good_default_fit(
      default_fit(imutk::test::shell_quote(mat) + " --variable GyroData --scale 0.00875 --units deg/s --rate 95"),
      "Gyroreadings.mat");
}

}  // namespace
