#include "imutk/stats/placement_results_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"
#include "imutk/stats/bootstrap.hpp"
#include "imutk/stats/demo_set.hpp"
#include "imutk/stats/placement_set.hpp"
#include "imutk/stats/pooled.hpp"
#include "placement_results_file_keys.hpp"
#include "shared_data.hpp"

namespace imutk::stats {
namespace {

TEST(PlacementResultsFile, ReadsPlacementResults) {
  const auto groups =
      read_placement_results(
          R"json({"groups": [{"position": "A", "motor": "enabled", "label": "outer corner", "pooled_std": 0.92,
                      "pooled_std_ci": [0.85, 1.01]},
                     {"position": "E", "motor": "disabled", "label": "near motor", "pooled_std": 0.11}]})json",
          "results.json")
          .groups;
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].group.position, "A");
  EXPECT_DOUBLE_EQ(groups[0].angle_std.value, 0.92);
  EXPECT_NEAR(groups[0].angle_std.sigma, 0.16 / (2.0 * 1.959964), 1e-6);  // 95 % by default
  EXPECT_EQ(groups[1].angle_std.sigma, 0.0);                              // no interval
  EXPECT_THROW((void)read_placement_results(R"json({"groups": [{"position": "A"}]})json", "r.json"), InputError);
}

TEST(PlacementResultsFile, SigmaComesFromTheBootstrapIntervalWhenPresent) {
  const auto groups =
      read_placement_results(
          R"json({"confidence": 0.9, "groups": [{"position": "A", "pooled_std": 0.9, "pooled_std_ci": [0.89, 0.91],
                                             "pooled_std_bootstrap_ci": [0.7, 1.1]}]})json",
          "results.json")
          .groups;
  EXPECT_NEAR(groups[0].angle_std.sigma, 0.4 / (2.0 * 1.644854), 1e-6);
}

TEST(PlacementResultsFile, TheSchemaVersion1ThesisResultsStillRead) {
  // placement-compare on ../shared/thesis/placements.json at commit 3c538fc (test/data/schema_v1/README.md).
  const std::string path = "test/data/schema_v1/thesis_results.json";
  const PlacementResults results = read_placement_results(read_file(path), path);
  ASSERT_EQ(results.groups.size(), 6u);
  EXPECT_EQ(qualified_name(results.groups[0].group), "A");
  EXPECT_EQ(results.groups[5].group.conditions, (std::vector<GroupCondition>{{"motor", "disabled"}}));
  EXPECT_EQ(qualified_name(results.groups[5].group), "E (motor disabled)");
}

TEST(PlacementResultsFile, AFileOfThePreviousReleaseStillReads) {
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
TEST(PlacementResultsFile, GroupsAreNamedByTheConditionsNotAtTheirReferenceLevel) {
  const auto study = read_placement_results(
                         R"json({"design": {"factors": [{"name": "mount", "levels": ["foam", "screw"]},
                                     {"name": "motor", "levels": ["enabled", "disabled"]}]},
              "groups": [{"name": "c", "placement": "c", "conditions": {"mount": "foam", "motor": "enabled"},
                          "pooled_std": 0.5},
                         {"name": "c (motor disabled, mount screw)", "placement": "c",
                          "conditions": {"mount": "screw", "motor": "disabled"}, "pooled_std": 0.3}]})json",
                         "results.json")
                         .groups;
  EXPECT_EQ(qualified_name(study[0].group), "c");
  const GroupId& second = study[1].group;
  EXPECT_EQ(second.position, "c");
  EXPECT_EQ(second.conditions, (std::vector<GroupCondition>{{"mount", "screw"}, {"motor", "disabled"}}));
  EXPECT_EQ(qualified_name(second), "c (mount screw, motor disabled)");

  const auto by_hand = read_placement_results(
                           R"json({"groups": [{"position": "A", "motor": "enabled", "pooled_std": 0.9},
                         {"position": "E", "motor": "enabled", "pooled_std": 0.4},
                         {"position": "E", "motor": "disabled", "pooled_std": 0.1}]})json",
                           "hand.json")
                           .groups;
  EXPECT_EQ(qualified_name(by_hand[0].group), "A");
  EXPECT_EQ(qualified_name(by_hand[1].group), "E");
  EXPECT_EQ(qualified_name(by_hand[2].group), "E (motor disabled)");
}

TEST(PlacementResultsFile, NlohmannErrorsBecomeInputErrorsNamingTheFile) {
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
TEST(PlacementResultsFile, PlacementResultsWithImpossibleStdsAreInputErrors) {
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

// The demo study analysed as placement-compare does, without the report: its file (with a part from a layer above,
// as --simulate adds one) read back whole writes the same bytes again.
PlacementResultsFile demo_file() {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "imutk_results_file_test";
  const PlacementSet set = load_placement_set(read_manifest(write_demo_set(dir)));
  const PlacementStats stats = analyse(set);
  PlacementResultsFile file =
      placement_results_file(set, stats, recommend(stats, parse_criterion("std")), {"a finding"},
                             {"placements.json", "", "", "test 0", "cmd", "2026-01-01T00:00:00Z", {}});
  file.parts["balance_prediction_lqr"] = {{"plant", {{"name", "thesis-text"}}}};
  return file;
}

TEST(PlacementResultsFile, TheNewestWritersOutputReadsBackEqual) {
  const PlacementResultsFile file = demo_file();
  ASSERT_EQ(file.groups.size(), 6u);
  const std::string written = to_json(file).dump(2);
  const PlacementResultsFile read = read_placement_results_file(written, "results.json");
  EXPECT_EQ(to_json(read).dump(2), written);
  EXPECT_EQ(read.groups[5].stats.name, file.groups[5].stats.name);
  EXPECT_EQ(read.groups[5].stats.id.conditions, file.groups[5].stats.id.conditions);
  EXPECT_EQ(read.recommendation.front().candidates.size(), file.recommendation.front().candidates.size());
  EXPECT_EQ(read.parts.at("balance_prediction_lqr").at("plant").at("name"), "thesis-text");
  // The consumers' view agrees with the analysis' own (placement-compare --simulate uses the latter).
  const PlacementResults noise = read_placement_results(written, "results.json");
  ASSERT_EQ(noise.groups.size(), 6u);
  EXPECT_EQ(qualified_name(noise.groups[5].group), file.groups[5].stats.name);
  EXPECT_DOUBLE_EQ(noise.groups[2].angle_std.value, file.groups[2].stats.pooled.value);
}

TEST(PlacementResultsFile, AnUnknownKeyAtANestedLevelIsRefusedNamingItsPath) {
  const nlohmann::ordered_json good = to_json(demo_file());
  const auto refusal = [&](const std::function<void(nlohmann::ordered_json&)>& edit) -> std::string {
    nlohmann::ordered_json bad = good;
    edit(bad);
    for (const auto read : {+[](const std::string& t) { (void)read_placement_results_file(t, "r.json"); },
                            +[](const std::string& t) { (void)read_placement_results(t, "r.json"); }}) {
      try {
        read(bad.dump());
        return "";
      } catch (const InputError& error) {
        if (std::string(error.what()).find("r.json") == std::string::npos) return "no file name";
      }
    }
    try {
      (void)read_placement_results_file(bad.dump(), "r.json");
    } catch (const InputError& error) {
      return error.what();
    }
    return "";
  };
  const auto names = [](const std::string& message, const std::string& path) {
    return message.find("unknown key '" + path + "'") != std::string::npos;
  };
  EXPECT_EQ(refusal([](auto&) {}), "");
  EXPECT_PRED2(names, refusal([](auto& j) { j["groups"][3]["conditions"]["foo"] = "x"; }), "groups[3].conditions.foo");
  EXPECT_PRED2(names, refusal([](auto& j) { j["groups"][0]["recordings"][1]["oadev"][2]["sigma"] = 1; }),
               "groups[0].recordings[1].oadev[2].sigma");
  EXPECT_PRED2(names,
               refusal([](auto& j) { j["tests"]["across_placements"][0]["pairwise"]["comparisons"][0]["q"] = 1; }),
               "tests.across_placements[0].pairwise.comparisons[0].q");
  EXPECT_PRED2(names, refusal([](auto& j) { j["recommendation"][0]["candidates"][0]["extra"] = 1; }),
               "recommendation[0].candidates[0].extra");
  EXPECT_PRED2(names, refusal([](auto& j) { j["provenance"]["user"] = "me"; }), "provenance.user");
  EXPECT_PRED2(names, refusal([](auto& j) { j["motor"] = "on"; }), "motor");
  // Groups named otherwise than by the rule, or a key renamed in version 2, are refused too.
  EXPECT_NE(refusal([](auto& j) { j["groups"][0]["name"] = "Z"; }).find("groups[0].name"), std::string::npos);
  EXPECT_NE(refusal([](auto& j) { j["groups"][5]["motor"] = "disabled"; }).find("groups[5].motor"), std::string::npos);
}

TEST(PlacementResultsFile, TheWholeFileReaderNamesTheVersionItDoesNotRead) {
  const std::string path = "test/data/schema_v1/thesis_results.json";
  try {
    (void)read_placement_results_file(read_file(path), path);
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("version 1"), std::string::npos) << error.what();
  }
}

TEST(PlacementResultsFile, AHandWrittenFileWithAnUnknownGroupKeyIsRefused) {
  try {
    (void)read_placement_results(R"json({"groups": [{"position": "A", "pooled_std": 0.9, "n": 6}]})json", "r.json");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("unknown key 'groups[0].n'"), std::string::npos) << error.what();
  }
}

// Which interval gives R_measure's sigma: replicate a placement group many times (6 recordings of autocorrelated
// angle noise, AR(1) with phi = 0.99 as a slowly wandering accelerometer angle, 4000 samples each) and compare the
// spread of the pooled std over replications with the 1-sigma each interval implies. The chi-squared interval
// counts 24 000 independent samples and is several times too narrow; the bootstrap over recordings is close.
TEST(PlacementResultsFile, BootstrapSigmaMatchesTheSpreadOfPooledStdAndChiSquaredDoesNot) {
  constexpr int replications = 300, recordings = 6, samples = 4000;
  constexpr double phi = 0.99, confidence = 0.95, z = 1.959963985;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> pooled, chi_squared_sigma, bootstrap_sigma;
  BootstrapOptions bootstrap;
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
    const PooledStd p = pooled_std(stds, counts, confidence);
    pooled.push_back(p.value);
    chi_squared_sigma.push_back((p.ci.hi - p.ci.lo) / (2 * z));
    bootstrap.seed = static_cast<std::uint64_t>(r + 1);
    const Interval b = bootstrap_interval(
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
  EXPECT_LT(mean_of(chi_squared_sigma), observed / 3.0)
      << "chi-squared " << mean_of(chi_squared_sigma) << " vs observed " << observed;
  EXPECT_GT(mean_of(bootstrap_sigma), 0.6 * observed) << "bootstrap " << mean_of(bootstrap_sigma);
  EXPECT_LT(mean_of(bootstrap_sigma), 1.4 * observed) << "bootstrap " << mean_of(bootstrap_sigma);
}

namespace key_tables {

using Keys = std::set<std::string>;
using Seen = std::map<std::string, Keys>;  // table name -> the keys written in objects of that table

template <std::size_t N>
Keys keys_of(const json_keys::KeyTable<N>& table) {
  return {table.begin(), table.end()};
}

// Each object's table and the tables of its members (arrays: of their elements), as the writer nests them.
struct Object {
  Keys table;
  std::map<std::string, std::string> children;
};
std::map<std::string, Object> layout() {
  namespace K = results_keys;
  return {
      {"root",
       {keys_of(K::root),
        {{"signal", "signal"},
         {"design", "design"},
         {"recommendation", "recommendation"},
         {"groups", "group"},
         {"tests", "tests"},
         {"provenance", "provenance"}}}},
      {"signal", {keys_of(K::signal), {}}},
      {"design", {keys_of(K::design), {{"factors", "factor"}}}},
      {"factor", {keys_of(K::factor), {}}},
      {"recommendation", {keys_of(K::recommendation), {{"candidates", "candidate"}}}},
      {"candidate", {keys_of(K::candidate), {}}},
      {"group",
       {keys_of(K::group),
        {{"quality", "quality"},
         {"excluded", "excluded"},
         {"recordings", "recording"},
         {"oadev", "group_point"},
         {"published", "published"}}}},
      {"quality", {keys_of(K::quality), {}}},
      {"excluded", {keys_of(K::excluded), {}}},
      {"recording", {keys_of(K::recording), {{"oadev", "recording_point"}}}},
      {"recording_point", {keys_of(K::recording_point), {}}},
      {"group_point", {keys_of(K::group_point), {}}},
      {"published", {keys_of(K::published), {{"std", "check"}, {"mean", "check"}}}},
      {"check", {keys_of(K::check), {}}},
      {"tests", {keys_of(K::tests), {{"across_placements", "across"}, {"paired", "paired"}}}},
      {"across",
       {keys_of(K::across),
        {{"primary", "f_test"},
         {"brown_forsythe_on_log_stds", "f_test"},
         {"sample_level_brown_forsythe", "f_test"},
         {"pairwise", "pairwise"},
         {"ranking", "ranking"}}}},
      {"f_test", {keys_of(K::f_test), {}}},
      {"pairwise", {keys_of(K::pairwise), {{"comparisons", "comparison"}}}},
      {"comparison", {keys_of(K::comparison), {}}},
      {"ranking", {keys_of(K::ranking), {}}},
      {"paired", {keys_of(K::paired), {{"std", "comparison"}, {"mean_shift", "mean_shift"}}}},
      {"mean_shift", {keys_of(K::mean_shift), {}}},
      {"provenance", {keys_of(K::provenance), {{"recordings", "provenance_recording"}}}},
      {"provenance_recording", {keys_of(K::provenance_recording), {}}},
  };
}

void walk(const nlohmann::ordered_json& value, const std::string& table, const std::map<std::string, Object>& tables,
          Seen& seen) {
  if (value.is_array()) {
    for (const auto& element : value) walk(element, table, tables, seen);
    return;
  }
  ASSERT_TRUE(value.is_object()) << table;
  const Object& object = tables.at(table);
  for (const auto& [key, member] : value.items()) {
    if (table == "root" && (key.rfind("balance_prediction", 0) == 0 || key.rfind("placement_map", 0) == 0)) continue;
    seen[table].insert(key);
    if (const auto child = object.children.find(key); child != object.children.end())
      walk(member, child->second, tables, seen);
  }
}

Seen keys_written(const PlacementResultsFile& file) {
  Seen seen;
  walk(to_json(file), "root", layout(), seen);
  return seen;
}

}  // namespace key_tables

// Every object of the demo's file, with a balance recommendation and a group's published figures added (the keys a
// std ranking of the demo does not write), holds only its table's keys, and every key of every table is written.
TEST(PlacementResultsFile, TheWriterUsesExactlyTheKeysOfEachTable) {
  PlacementResultsFile file = demo_file();
  Recommendation balance = file.recommendation.front();
  balance.criterion_key = "balance";
  balance.ranking_rule = "share of runs that stayed up";
  balance.candidates.front().summary = "9 of 10 runs stayed up";
  balance.candidates.front().measures = {{"success_rate", 0.9}, {"runs", 10.0}};
  file.recommendation.push_back(balance);
  file.groups[1].has_published = true;
  file.groups[1].stats.published_std = PublishedCheck{0.5, 2, 0.51, 0.01, 0.005, false};
  file.groups[1].stats.published_mean = PublishedCheck{44.0, 1, 44.02, 0.02, 0.05, true};
  file.groups[2].excluded.push_back({"groups[2].recordings[5]", "c6.csv", "--exclude"});
  key_tables::Seen seen = key_tables::keys_written(file);
  for (const auto& [name, object] : key_tables::layout()) EXPECT_EQ(seen[name], object.table) << name;
  // The file reads back through the same tables.
  const std::string written = to_json(file).dump(2);
  EXPECT_EQ(to_json(read_placement_results_file(written, "results.json")).dump(2), written);
}

// The thesis study's file as placement-compare writes it: only the tables' keys, and all of them but the balance
// criterion's (a std ranking writes no summary, measures or ranking rule) and an excluded recording's (none is).
TEST(PlacementResultsFile, TheThesisFileUsesTheKeysOfEachTable) {
  IMUTK_REQUIRE_SHARED(manifest_path, "thesis/placements.json");
  const PlacementSet set = load_placement_set(read_manifest(manifest_path));
  const PlacementStats stats = analyse(set);
  const PlacementResultsFile file =
      placement_results_file(set, stats, recommend(stats, parse_criterion("std")), {"a finding"},
                             {"placements.json", "", "", "test 0", "cmd", "2026-01-01T00:00:00Z", {}});
  key_tables::Seen seen = key_tables::keys_written(file);
  const std::map<std::string, key_tables::Keys> unwritten = {{"recommendation", {"ranking_rule"}},
                                                             {"candidate", {"summary", "measures"}},
                                                             {"excluded", {"entry", "source", "reason"}}};
  for (const auto& [name, object] : key_tables::layout()) {
    key_tables::Keys expected = object.table;
    if (const auto skip = unwritten.find(name); skip != unwritten.end())
      for (const auto& key : skip->second) expected.erase(key);
    EXPECT_EQ(seen[name], expected) << name;
  }
}

}  // namespace
}  // namespace imutk::stats
