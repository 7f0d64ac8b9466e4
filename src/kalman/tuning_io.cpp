#include "imutk/kalman/tuning_io.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <ctime>
#include <sstream>

#include "imutk/core/error.hpp"
#include "imutk/core/json_input.hpp"
#include "imutk/core/number_format.hpp"
#include "imutk/noise/kalibr.hpp"

namespace imutk::kalman {
namespace {

using nlohmann::json;
using json_input::Node;

SteadyState steady_state_from(const Node& node) {
  node.only_keys({"angle_std", "bias_std", "gain", "innovation_std", "bandwidth_hz", "time_constant_s",
                  "slowest_time_constant_s", "prior_covariance"});
  SteadyState s;
  s.angle_std = node.at("angle_std").number();
  s.bias_std = node.at("bias_std").number();
  s.gain = {node.at("gain")[0].number(), node.at("gain")[1].number()};
  s.innovation_std = node.at("innovation_std").number();
  s.bandwidth_hz = node.at("bandwidth_hz").number();
  s.time_constant_s = node.at("time_constant_s").number();
  s.slowest_time_constant_s = node.at("slowest_time_constant_s").number();
  const Node prior = node.at("prior_covariance");
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c) s.prior(r, c) = prior[r][c].number();
  return s;
}

FilterConstants<double> constants_from(const Node& node) {
  return {node.at("Q_angle").number(), node.at("Q_bias").number(), node.at("R_measure").number()};
}

// The keys of to_json(KalmanTuning), and `context`: those the file adds beside them at that level.
KalmanTuning tuning_from(const Node& node, std::vector<std::string> context) {
  for (const char* key : {"Q_angle", "Q_bias", "R_measure", "dt", "sigma", "basis", "gyro_channel", "units",
                          "derivation", "steady_state", "defaults_comparison"})
    context.emplace_back(key);
  node.only_keys(context);
  KalmanTuning t;
  t.constants = constants_from(node);
  t.dt = node.at("dt").number();
  const Node sigma = node.at("sigma");
  sigma.only_keys({"Q_angle", "Q_bias", "R_measure"});
  t.q_angle_sigma = sigma.at("Q_angle").number();
  t.q_bias_sigma = sigma.at("Q_bias").number();
  t.r_measure_sigma = sigma.at("R_measure").number();
  node.at("basis").only_keys({"Q_bias", "R_measure"});
  t.q_bias_basis = node.at("basis").at("Q_bias").string();
  t.r_measure_basis = node.at("basis").at("R_measure").string();
  t.gyro_channel = node.at("gyro_channel").string();
  const Node derivation = node.at("derivation");
  for (std::size_t i = 0; i < derivation.size(); ++i) {
    const Node step = derivation[i];
    step.only_keys({"quantity", "expression", "value", "sigma", "units"});
    t.derivation.push_back({step.at("quantity").string(), step.at("expression").string(),
                            step.at("value").number(), step.at("sigma").number(), step.at("units").string()});
  }
  t.steady_state = steady_state_from(node.at("steady_state"));
  // The units are the writer's constants (to_json), checked for their keys only.
  node.at("units").only_keys({"Q_angle", "Q_bias", "R_measure", "dt", "angle_std", "bias_std", "gain", "bandwidth_hz",
                              "time_constant_s", "slowest_time_constant_s"});
  const Node defaults = node.at("defaults_comparison");
  defaults.only_keys(
      {"Q_angle", "Q_bias", "R_measure", "steady_state", "angle_error_std", "tuned_angle_error_std", "error_ratio"});
  DefaultsComparison& d = t.defaults_comparison;
  d.constants = constants_from(defaults);
  d.steady_state = steady_state_from(defaults.at("steady_state"));
  d.angle_error_std = defaults.at("angle_error_std").number();
  d.tuned_angle_error_std = defaults.at("tuned_angle_error_std").number();
  d.error_ratio = defaults.at("error_ratio").number();
  return t;
}

// User text (file names, channel names, labels) inside a // comment of the header: a line break or a backslash
// (line continuation) would carry the rest into code, and "/*" or "*/" would open or close block comments around it,
// so those are replaced, as is everything a text reader takes as a line break or refuses (noise::file_comment_text:
// NUL, C1 controls, U+2028, invalid UTF-8); everything else (UTF-8 included) is kept.
std::string comment_text(std::string text) {
  text = noise::file_comment_text(text);
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte < 0x20 || byte == 0x7f || byte == '\\') text[i] = '_';
    if (i > 0 && ((text[i - 1] == '/' && text[i] == '*') || (text[i - 1] == '*' && text[i] == '/'))) text[i] = '_';
  }
  return text;
}

bool is_identifier(const std::string& name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name.front()))) return false;
  return std::all_of(name.begin(), name.end(),
                     [](char c) { return c == '_' || (std::isalnum(static_cast<unsigned char>(c)) && c > 0); });
}

}  // namespace

nlohmann::json to_json(const TuningFile& file) {
  json out;
  if (file.single) {
    out = to_json(*file.single);
    if (file.r_measure_from_accelerometers) out["R_measure_from_accelerometers"] = *file.r_measure_from_accelerometers;
  } else {
    json groups = json::array();
    for (const PlacementTuning& g : file.groups) {
      json entry = to_json(g.tuning);
      entry["name"] = qualified_name(g.group);
      entry["position"] = g.group.position;
      entry["label"] = g.group.label;
      if (!g.group.conditions.empty()) {
        json conditions = json::object();
        for (const GroupCondition& c : g.group.conditions) conditions[c.factor] = c.level;
        entry["conditions"] = conditions;
      }
      entry["pooled_std"] = g.pooled_std;
      groups.push_back(entry);
    }
    out["groups"] = groups;
  }
  out["source"] = file.source;
  out["schema_version"] = tuning_file_schema_version;
  return out;
}

TuningFile read_tuning_file(std::string_view text, const std::string& source) {
  return json_input::read(text, source, [](const Node& root) {
    const int version = json_input::schema_version(root, tuning_file_schema_version, "Kalman tuning");
    TuningFile file;
    file.source = root.string_or("source", "");
    if (const auto groups = root.find("groups")) {
      root.only_keys({"schema_version", "source", "groups"});
      for (std::size_t i = 0; i < groups->size(); ++i) {
        const Node g = (*groups)[i];
        std::vector<std::string> group_keys = {"name", "position", "label", "conditions", "pooled_std"};
        if (version < 2) group_keys.emplace_back("motor");
        const KalmanTuning tuning = tuning_from(g, group_keys);
        GroupId group{g.at("position").string(), g.string_or("label", ""), {}};
        // Version 1 kept the motor state in its own key, first in the name; it is the condition it always was.
        if (const std::string motor = version < 2 ? g.string_or("motor", "") : ""; !motor.empty())
          group.conditions.push_back({"motor", motor});
        if (const auto conditions = g.find("conditions"))
          for (const auto& [factor, level] : conditions->members())
            group.conditions.push_back({factor, level.string()});
        if (const auto name = g.find("name"); name && name->string() != qualified_name(group))
          name->fail("is not the group's name '" + qualified_name(group) + "'");
        file.groups.push_back({std::move(group), g.at("pooled_std").number(), tuning});
      }
    } else {
      file.single = tuning_from(root, {"schema_version", "source", "R_measure_from_accelerometers"});
      if (const auto r = root.find("R_measure_from_accelerometers")) file.r_measure_from_accelerometers = r->number();
    }
    return file;
  });
}

nlohmann::json to_json(const SteadyState& steady) {
  return {{"angle_std", steady.angle_std},
          {"bias_std", steady.bias_std},
          {"gain", {steady.gain[0], steady.gain[1]}},
          {"innovation_std", steady.innovation_std},
          {"bandwidth_hz", steady.bandwidth_hz},
          {"time_constant_s", steady.time_constant_s},
          {"slowest_time_constant_s", steady.slowest_time_constant_s},
          {"prior_covariance", {{steady.prior(0, 0), steady.prior(0, 1)}, {steady.prior(1, 0), steady.prior(1, 1)}}}};
}

nlohmann::json to_json(const KalmanTuning& tuning) {
  json derivation = json::array();
  for (const auto& step : tuning.derivation)
    derivation.push_back({{"quantity", step.quantity},
                          {"expression", step.expression},
                          {"value", step.value},
                          {"sigma", step.sigma},
                          {"units", step.units}});
  const auto& d = tuning.defaults_comparison;
  return {{"Q_angle", tuning.constants.q_angle},
          {"Q_bias", tuning.constants.q_bias},
          {"R_measure", tuning.constants.r_measure},
          {"dt", tuning.dt},
          {"sigma", {{"Q_angle", tuning.q_angle_sigma}, {"Q_bias", tuning.q_bias_sigma}, {"R_measure", tuning.r_measure_sigma}}},
          {"basis", {{"Q_bias", tuning.q_bias_basis}, {"R_measure", tuning.r_measure_basis}}},
          {"gyro_channel", tuning.gyro_channel},
          {"units",
           {{"Q_angle", "deg^2/s"},
            {"Q_bias", "(deg/s)^2/s"},
            {"R_measure", "deg^2"},
            {"dt", "s"},
            {"angle_std", "deg"},
            {"bias_std", "deg/s"},
            {"gain", {"deg/deg", "(deg/s)/deg"}},
            {"bandwidth_hz", "Hz"},
            {"time_constant_s", "s"},
            {"slowest_time_constant_s", "s"}}},
          {"derivation", derivation},
          {"steady_state", to_json(tuning.steady_state)},
          {"defaults_comparison",
           {{"Q_angle", d.constants.q_angle},
            {"Q_bias", d.constants.q_bias},
            {"R_measure", d.constants.r_measure},
            {"steady_state", to_json(d.steady_state)},
            {"angle_error_std", d.angle_error_std},
            {"tuned_angle_error_std", d.tuned_angle_error_std},
            {"error_ratio", d.error_ratio}}}};
}

namespace {

std::string today_utc() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d", &tm);
  return buffer;
}

}  // namespace

std::string format_tuning(const KalmanTuning& t) {
  std::ostringstream out;
  out << "derivation:\n";
  for (const auto& step : t.derivation) {
    out << "  " << step.quantity << " = " << format_number(step.value);
    if (step.sigma > 0.0) out << " +- " << format_number(step.sigma, digits::ratio);
    out << " " << step.units << "   [" << step.expression << "]\n";
  }
  const auto& s = t.steady_state;
  const auto& d = t.defaults_comparison;
  out << "Q_angle   = " << format_number(t.constants.q_angle) << " deg^2/s\n"
      << "Q_bias    = " << format_number(t.constants.q_bias) << " (deg/s)^2/s\n"
      << "R_measure = " << format_number(t.constants.r_measure) << " deg^2\n"
      << "dt        = " << format_number(t.dt) << " s\n"
      << "steady state: angle std " << format_number(s.angle_std, digits::measured) << " deg, bias std "
      << format_number(s.bias_std, digits::measured) << " deg/s, gain [" << format_number(s.gain[0], digits::gain)
      << ", " << format_number(s.gain[1], digits::gain) << "], bandwidth "
      << format_number(s.bandwidth_hz, digits::measured) << " Hz (time constant "
      << format_number(s.time_constant_s, digits::measured) << " s); start-up errors "
      << "(gyro offset) decay with " << format_number(s.slowest_time_constant_s, digits::measured) << " s\n"
      << "library defaults (0.001, 0.003, 0.03): angle error std " << format_number(d.angle_error_std, digits::measured)
      << " deg on this sensor, " << format_number(d.error_ratio, digits::ratio) << " x the tuned filter's\n";
  return out.str();
}

std::string firmware_header(const KalmanTuning& tuning, const HeaderInfo& info) {
  return firmware_header(std::vector<HeaderEntry>{{info.prefix, "", tuning}}, info);
}

std::string firmware_header(const std::vector<HeaderEntry>& entries, const HeaderInfo& info) {
  if (entries.empty()) throw UsageError("a firmware header needs at least one set of constants");
  const auto check_prefix = [](const std::string& prefix) {
    if (!is_identifier(prefix)) throw UsageError("header prefix '" + prefix + "' is not a C identifier");
  };
  check_prefix(info.prefix);
  for (const auto& entry : entries) check_prefix(entry.prefix);
  std::ostringstream out;
  const std::string guard = info.prefix + "_TUNING_H";
  out << "// Kalman filter constants for the TKJ Electronics KalmanFilter library, generated by imutk qr-tune.\n"
      << "// Date: " << comment_text(info.date.empty() ? today_utc() : info.date) << "\n"
      << "// Source: " << comment_text(info.source) << "\n"
      << "// Units: angle in deg, rate in deg/s, dt in s (the library's getAngle(newAngle, newRate, dt)).\n"
      << "#ifndef " << guard << "\n#define " << guard << "\n";
  const std::string gyro = comment_text(info.gyro_fit), accel = comment_text(info.accel_fit);
  // Where a constant came from and the quality of the fit behind it, beside the constant.
  const auto evidence = [](const std::string& basis, const std::string& fit) {
    return "; from " + comment_text(basis) + (fit.empty() ? std::string() : ", fit of " + fit);
  };
  for (const auto& entry : entries) {
    const KalmanTuning& t = entry.tuning;
    const std::string& p = entry.prefix;
    out << "\n";
    if (!entry.description.empty()) out << "// " << comment_text(entry.description) << "\n";
    const auto constant = [](double value) { return format_number(value, digits::float_round_trip); };
    out << "// Loop: dt = " << format_number(t.dt) << " s (" << format_number(1.0 / t.dt) << " Hz). Q_bias from "
        << comment_text(t.q_bias_basis) << "; R_measure from " << comment_text(t.r_measure_basis) << ".\n"
        << "// Predicted steady state: angle std " << format_number(t.steady_state.angle_std) << " deg, bias std "
        << format_number(t.steady_state.bias_std) << " deg/s, gain [" << format_number(t.steady_state.gain[0]) << ", "
        << format_number(t.steady_state.gain[1]) << "], accelerometer-path bandwidth "
        << format_number(t.steady_state.bandwidth_hz) << " Hz.\n"
        << "// The library defaults (0.001, 0.003, 0.03) would give an angle error std of "
        << format_number(t.defaults_comparison.angle_error_std) << " deg on this sensor.\n"
        << "#define " << p << "_Q_ANGLE " << constant(t.constants.q_angle) << "f   // deg^2/s: gyro angle random walk"
        << evidence("N", gyro) << "\n"
        << "#define " << p << "_Q_BIAS " << constant(t.constants.q_bias) << "f    // (deg/s)^2/s: gyro bias drift"
        << evidence(t.q_bias_basis, t.q_bias_basis == "given" ? "" : gyro) << "\n"
        << "#define " << p << "_R_MEASURE " << constant(t.constants.r_measure)
        << "f // deg^2: accelerometer-angle variance per sample"
        << evidence(t.r_measure_basis, t.r_measure_basis == "measured angle std" ? "" : accel) << "\n"
        << "// Apply to a Kalman object, e.g. in setup():  " << p << "_APPLY(kalmanX);\n"
        << "#define " << p << "_APPLY(filter)             \\\n"
        << "  do {                                    \\\n"
        << "    (filter).setQangle(" << p << "_Q_ANGLE);     \\\n"
        << "    (filter).setQbias(" << p << "_Q_BIAS);       \\\n"
        << "    (filter).setRmeasure(" << p << "_R_MEASURE); \\\n"
        << "  } while (0)\n";
  }
  out << "\n#endif  // " << guard << "\n";
  return out.str();
}

}  // namespace imutk::kalman
