// Issue 24: the noise fit file's results[].noise is read strictly. Every file the current writer produces reads
// (default fit, --method gmwm, SIN lines, --datasheet, on the EPFL log and a generated 6-axis log), and an unknown
// key injected at any depth of those files is refused naming its full path; the writers write exactly the keys of
// the tables beside them.
#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "imutk/core/error.hpp"
#include "imutk/noise/analysis.hpp"
#include "imutk/noise/datasheet.hpp"
#include "imutk/noise/fit_file.hpp"
#include "imutk/noise/spectrum.hpp"
#include "imutk/noise/terms.hpp"
#include "sanitized_build.hpp"
#include "shared_data.hpp"

namespace imutk::noise {
namespace {

using Json = nlohmann::ordered_json;
using test::run_command;
using test::shell_quote;

std::string allan_variance(const std::string& arguments) {
  const auto r =
      run_command((test::binary_dir() / "allan-variance").string() + " " + arguments + " --fit --format json -q");
  EXPECT_EQ(r.exit_code, 0) << arguments << ": " << r.err;
  return r.out;
}

// A generated 6-axis log (gyro and accelerometer channels) and beside it a gyro channel gl with a 3 Hz line, for SIN.
std::string six_axis_log(const test::TempDir& dir) {
  const std::string csv = (dir.path() / "six.csv").string();
  const auto r = run_command((test::binary_dir() / "imu-synth").string() +
                             " --preset mpu6050-6axis --channel gl:white=0.005,sine=0.01,sine_hz=3,units=deg/s"
                             " --duration 10min --rate 100 -q -o " +
                             shell_quote(csv));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return csv;
}

// A Gauss-Markov process whose correlation time (2000 s) is beyond a 10-minute log: its tau_c ends on the fit's upper
// limit, which the writer reports as {"value", "bound", "units"}.
std::string long_markov_log(const test::TempDir& dir) {
  const std::string csv = (dir.path() / "markov.csv").string();
  const auto r = run_command((test::binary_dir() / "imu-synth").string() +
                             " --channel gx:white=0.002,gm_sigma=0.5,gm_tau=2000,units=deg/s"
                             " --duration 10min --rate 100 --seed 3 -q -o " +
                             shell_quote(csv));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return csv;
}

// Where to inject an unknown key: paths of objects through results[0].noise, each one the writer writes.
struct Site {
  std::vector<std::string> path;  // keys, or "[0]" for an array's first element
  std::string expected;           // the refused key's path in the error message
};

Json* at_path(Json& root, const std::vector<std::string>& path) {
  Json* node = &root;
  for (const std::string& key : path) {
    if (key == "[0]") {
      if (!node->is_array() || node->empty()) return nullptr;
      node = &(*node)[0];
    } else {
      if (!node->is_object() || !node->contains(key)) return nullptr;
      node = &(*node)[key];
    }
  }
  return node->is_object() ? node : nullptr;
}

// Injects "misspelt" at each site present in `text` and expects the reader to refuse it naming the path; returns
// how many sites the file had. The untouched file must read.
int expect_strict(const std::string& text, const std::vector<Site>& sites, const std::string& what) {
  EXPECT_NO_THROW((void)read_fit_file(text, what)) << what;
  int found = 0;
  for (const Site& site : sites) {
    Json root = Json::parse(text);
    Json* node = at_path(root, site.path);
    if (!node) continue;
    ++found;
    (*node)["misspelt"] = 1;
    try {
      (void)read_fit_file(root.dump(), what);
      ADD_FAILURE() << what << ": unknown key at " << site.expected << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("unknown key '" + site.expected + "'"), std::string::npos)
          << what << ": " << e.what();
    }
  }
  return found;
}

std::vector<Site> sites() {
  const std::vector<std::vector<std::string>> paths = {
      {},
      {"fit"},
      {"fit", "N"},
      {"fit", "GM"},
      {"fit", "GM", "sigma"},
      {"fit", "LP"},
      {"fit", "SIN", "[0]"},
      {"fit", "SIN", "[0]", "amplitude"},
      {"fit", "dropped", "[0]"},
      {"fit", "model_average"},
      {"fit", "model_average", "candidates", "[0]"},
      {"fit", "model_average", "inclusion"},
      {"fit", "model_average", "inclusion", "N"},
      {"fit", "gmwm"},
      {"fit", "gmwm", "levels", "[0]"},
      {"fit", "gmwm", "candidates", "[0]"},
      {"fit", "gmwm", "processes"},
      {"fit", "gmwm", "uncertainty"},
      {"fit", "gmwm", "uncertainty", "parameters", "[0]"},
      {"slope"},
      {"slope", "N"},
      {"slope", "readings", "[0]"},
      {"converted"},
      {"converted", "N"},
      {"converted", "N", "deg/sqrt(h)"},
      {"converted", "GM"},
      {"allan_minimum"},
      {"allan_minimum", "datasheet"},
      {"allan_minimum", "datasheet", "deg/h"},
      {"upper_bounds"},
      {"upper_bounds", "K"},
      {"datasheet", "[0]"},
      {"spectrum"},
      {"spectrum", "bands"},
      {"spectrum", "lines", "[0]"},
      {"kalibr"},
  };
  std::vector<Site> out;
  for (const auto& path : paths) {
    Site site{{"results", "[0]", "noise"}, "results[0].noise"};
    for (const std::string& key : path) {
      site.path.push_back(key);
      site.expected += key == "[0]" ? key : "." + key;
    }
    site.expected += ".misspelt";
    out.push_back(site);
  }
  return out;
}

// The keys written in each object of results[].noise that has a table beside its writer (analysis.hpp's noise_keys,
// spectrum.hpp, datasheet.hpp), by table name; a model's terms and SIN lines are not its table's keys.
using Seen = std::map<std::string, std::set<std::string>>;

template <std::size_t N>
std::set<std::string> table_keys(const std::array<std::string_view, N>& table) {
  return {table.begin(), table.end()};
}

std::map<std::string, std::set<std::string>> noise_tables() {
  namespace K = noise_keys;
  return {{"noise", table_keys(K::noise)},
          {"fit", table_keys(K::fit)},
          {"estimate", table_keys(K::estimate)},
          {"sinusoid", table_keys(K::sinusoid)},
          {"dropped", table_keys(K::dropped)},
          {"dropped_line", table_keys(K::dropped_line)},
          {"model_average", table_keys(K::model_average)},
          {"average_candidate", table_keys(K::average_candidate)},
          {"inclusion", table_keys(K::inclusion)},
          {"slope", table_keys(K::slope)},
          {"reading", table_keys(K::reading)},
          {"converted_value", table_keys(K::converted_value)},
          {"upper_bound", table_keys(K::upper_bound)},
          {"allan_minimum", table_keys(K::allan_minimum)},
          {"allan_minimum_value", table_keys(K::allan_minimum_value)},
          {"datasheet_row", table_keys(datasheet_keys::row)},
          {"spectrum", table_keys(spectrum_keys::spectrum)},
          {"bands", table_keys(spectrum_keys::bands)},
          {"line", table_keys(spectrum_keys::line)}};
}

void note_keys(const Json& object, const std::string& table, Seen& seen) {
  for (const auto& [key, value] : object.items()) seen[table].insert(key);
}
void note_each(const Json& array, const std::string& table, Seen& seen) {
  for (const Json& element : array) note_keys(element, table, seen);
}
void note_values(const Json& object, const std::string& table, Seen& seen) {
  for (const auto& [key, value] : object.items()) note_keys(value, table, seen);
}

// A model (fit, slope): its terms' estimates and SIN lines, its own keys under `table`.
void note_model(const Json& model, const std::string& table, Seen& seen) {
  for (const auto& [key, value] : model.items()) {
    if (term_named(key) || key == "gauss_markov") {
      if (value.contains("value")) {
        note_keys(value, "estimate", seen);
        continue;
      }
      for (const auto& [parameter, estimate] : value.items())
        if (estimate.is_object()) note_keys(estimate, "estimate", seen);
    } else if (key == sinusoid_term_name) {
      note_each(value, "sinusoid", seen);
      for (const Json& line : value) note_keys(line.at("amplitude"), "estimate", seen);
    } else {
      seen[table].insert(key);
    }
  }
}

void note_noise(const Json& noise, Seen& seen) {
  note_keys(noise, "noise", seen);
  const Json& fit = noise.at("fit");
  note_model(fit, "fit", seen);
  if (fit.contains("dropped")) note_each(fit.at("dropped"), "dropped", seen);
  if (fit.contains("dropped_lines")) note_each(fit.at("dropped_lines"), "dropped_line", seen);
  if (fit.contains("model_average")) {
    const Json& average = fit.at("model_average");
    note_keys(average, "model_average", seen);
    note_each(average.at("candidates"), "average_candidate", seen);
    note_values(average.at("inclusion"), "inclusion", seen);
  }
  note_model(noise.at("slope"), "slope", seen);
  note_each(noise.at("slope").at("readings"), "reading", seen);
  for (const auto& [term, entry] : noise.at("converted").items()) note_values(entry, "converted_value", seen);
  if (noise.contains("upper_bounds")) note_values(noise.at("upper_bounds"), "upper_bound", seen);
  if (noise.contains("allan_minimum")) {
    note_keys(noise.at("allan_minimum"), "allan_minimum", seen);
    note_values(noise.at("allan_minimum").at("datasheet"), "allan_minimum_value", seen);
  }
  if (noise.contains("datasheet")) note_each(noise.at("datasheet"), "datasheet_row", seen);
  if (noise.contains("spectrum")) {
    note_keys(noise.at("spectrum"), "spectrum", seen);
    note_keys(noise.at("spectrum").at("bands"), "bands", seen);
    note_each(noise.at("spectrum").at("lines"), "line", seen);
  }
}

TEST(FitFileStrict, TheEpflFitRefusesAnUnknownKeyAtEveryDepth) {
  IMUTK_REQUIRE_SHARED(csv, "real/epfl_gyro_100hz.csv");
  const int found = expect_strict(allan_variance(shell_quote(csv)), sites(), "epfl.json");
  EXPECT_GE(found, 15);  // noise, fit, its terms, model_average, slope, converted, allan_minimum, spectrum, kalibr
}

TEST(FitFileStrict, EveryWriterVariantReadsAndRefusesUnknownKeys) {
  test::TempDir dir;
  const std::string csv = six_axis_log(dir);
  const std::string datasheet = (dir.path() / "datasheet.json").string();
  std::ofstream(datasheet) << R"({"gyro": {"arw_deg_per_sqrt_h": 0.3, "bias_stability_deg_per_h": 5},
                                "accelerometer": {"vrw_m_per_s_per_sqrt_h": 0.02, "bias_stability_ug": 40}})";
  const std::string log = shell_quote(csv);
  const std::string markov = shell_quote(long_markov_log(dir));
  // The bootstrap's 100 replicates are slow under the sanitizers: the asymptotic sigmas there.
  const std::string gmwm = test::sanitized_build ? " --method gmwm --gmwm-uncertainty asymptotic"
                                                 : " --method gmwm --gmwm-uncertainty bootstrap";
  struct Variant {
    std::string arguments;
    std::vector<std::string> must_have;  // a site the variant's file has, so the test covers it
  };
  const std::vector<Variant> variants = {
      {log, {"model_average"}},
      {log + gmwm, {"gmwm", "uncertainty"}},
      {log + " --columns gl --terms Q,N,B,K,R,SIN", {"SIN"}},
      {log + " --datasheet " + shell_quote(datasheet), {"datasheet"}},
      {log + " --terms N,B,K", {"tau_min_reason"}},  // no LP: the automatic lower bound rises past the filter
      {markov + " --terms N,GM", {"bound"}},
  };
  Seen seen;
  for (const Variant& v : variants) {
    const std::string text = allan_variance(v.arguments);
    std::vector<Site> all = sites();
    EXPECT_GE(expect_strict(text, all, v.arguments), 12) << v.arguments;
    const Json root = Json::parse(text);
    for (const Json& result : root.at("results")) note_noise(result.at("noise"), seen);
    for (const std::string& key : v.must_have)
      EXPECT_TRUE(root.dump().find("\"" + key + "\"") != std::string::npos) << v.arguments << " lacks " << key;
    // Every channel (gyro and accelerometer) reads, not only the first.
    EXPECT_EQ(read_fit_file(text, v.arguments).models().size(), root.at("results").size()) << v.arguments;
  }
  // The writers write only their tables' keys, and together these variants write all of them but two: tau_max
  // (only with an upper --fit-range) and the dropped lines' keys (no line of these logs is dropped).
  for (const auto& [name, table] : noise_tables()) {
    for (const std::string& key : seen[name]) EXPECT_EQ(table.count(key), 1u) << name << " has " << key;
    for (const std::string& key : table) {
      if (!(name == "fit" && key == "tau_max") && name != "dropped_line") {
        EXPECT_EQ(seen[name].count(key), 1u) << name << " never writes " << key;
      }
    }
  }
}

}  // namespace
}  // namespace imutk::noise
