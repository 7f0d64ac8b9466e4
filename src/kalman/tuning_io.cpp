#include "imutk/kalman/tuning_io.hpp"

#include <boost/math/distributions/normal.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <iomanip>
#include <sstream>

#include "imutk/core/error.hpp"

namespace imutk::kalman {
namespace {

using nlohmann::json;

[[noreturn]] void malformed(const std::string& source, std::string_view text, const json::parse_error& error) {
  // parse_error::byte is the 1-based offset of the character where parsing failed.
  std::size_t line = 1, column = 1;
  const std::size_t end = std::min<std::size_t>(error.byte > 0 ? error.byte - 1 : 0, text.size());
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  throw InputError(source, line, column, std::string("malformed JSON: ") + error.what());
}

json parse(std::string_view text, const std::string& source) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& error) {
    malformed(source, text, error);
  }
}

const json& member(const json& object, const std::string& key, const std::string& where, const std::string& source) {
  if (!object.is_object()) throw InputError(source, 0, 0, where + " is not an object");
  const auto it = object.find(key);
  if (it == object.end()) throw InputError(source, 0, 0, "missing key '" + where + "." + key + "'");
  return *it;
}

double number(const json& value, const std::string& where, const std::string& source) {
  if (!value.is_number()) throw InputError(source, 0, 0, "'" + where + "' must be a number");
  return value.get<double>();
}

std::string text_of(const json& value, const std::string& where, const std::string& source) {
  if (!value.is_string()) throw InputError(source, 0, 0, "'" + where + "' must be a string");
  return value.get<std::string>();
}

noise::Estimate estimate(const json& value, const std::string& where, const std::string& source) {
  noise::Estimate e;
  e.value = number(member(value, "value", where, source), where + ".value", source);
  if (value.contains("sigma") && !value["sigma"].is_null())
    e.sigma = number(value["sigma"], where + ".sigma", source);
  if (value.contains("units")) e.units = text_of(value["units"], where + ".units", source);
  return e;
}

std::optional<noise::Estimate> optional_term(const json& fit, const char* key, const std::string& where,
                                             const std::string& source) {
  const auto it = fit.find(key);
  if (it == fit.end() || it->is_null()) return std::nullopt;
  return estimate(*it, where + "." + key, source);
}

// User text (file names, channel names, labels) inside a // comment of the header: a line break or a backslash
// (line continuation) would carry the rest into code, and "/*" or "*/" would open or close block comments around it,
// so those are replaced; everything else (UTF-8 included) is kept.
std::string comment_text(std::string text) {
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

std::vector<noise::NoiseModel> parse_noise_fit(std::string_view text, const std::string& source) {
  const json document = parse(text, source);
  const json& results = member(document, "results", "(root)", source);
  if (!results.is_array() || results.empty())
    throw InputError(source, 0, 0, "'results' must be a non-empty array");
  std::vector<noise::NoiseModel> models;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const std::string where = "results[" + std::to_string(i) + "]";
    const json& result = results[i];
    noise::NoiseModel model;
    model.channel = text_of(member(result, "channel", where, source), where + ".channel", source);
    const json& noise = member(result, "noise", where, source);
    // The channel's units: results[].units, else the noise object's own.
    if (result.contains("units"))
      model.units = text_of(result["units"], where + ".units", source);
    else
      model.units = text_of(member(noise, "units", where + ".noise", source), where + ".noise.units", source);
    const json& fit = member(noise, "fit", where + ".noise", source);
    const std::string fit_where = where + ".noise.fit";
    if (!fit.is_object()) throw InputError(source, 0, 0, "'" + fit_where + "' must be an object");
    model.Q = optional_term(fit, "Q", fit_where, source);
    model.N = optional_term(fit, "N", fit_where, source);
    model.B = optional_term(fit, "B", fit_where, source);
    model.K = optional_term(fit, "K", fit_where, source);
    model.R = optional_term(fit, "R", fit_where, source);
    for (const char* key : {"GM", "gauss_markov"}) {
      const auto gm = fit.find(key);
      if (gm == fit.end() || gm->is_null()) continue;
      const std::string gm_where = fit_where + "." + key;
      noise::GaussMarkov term;
      term.sigma = estimate(member(*gm, "sigma", gm_where, source), gm_where + ".sigma", source);
      term.correlation_time =
          estimate(member(*gm, "correlation_time", gm_where, source), gm_where + ".correlation_time", source);
      model.gauss_markov = term;
      break;
    }
    if (const auto lp = fit.find("LP"); lp != fit.end() && lp->is_object()) {
      const std::string lp_where = fit_where + ".LP";
      noise::LowPass filter;
      filter.bandwidth = estimate(member(*lp, "bandwidth", lp_where, source), lp_where + ".bandwidth", source);
      filter.sample_interval = lp->value("sample_interval", 0.0);
      model.low_pass = filter;
    }
    models.push_back(std::move(model));
  }
  return models;
}

NoiseFitContext parse_noise_fit_context(std::string_view text, const std::string& source) {
  const json document = parse(text, source);
  NoiseFitContext context;
  if (const auto input = document.find("input"); input != document.end() && input->is_object())
    if (const auto rate = input->find("rate_hz"); rate != input->end() && rate->is_number() && rate->get<double>() > 0.0)
      context.log_rate_hz = rate->get<double>();
  if (const auto results = document.find("results"); results != document.end() && results->is_array())
    for (const json& result : *results) {
      const json* fit = result.contains("noise") && result["noise"].is_object() && result["noise"].contains("fit")
                            ? &result["noise"]["fit"]
                            : nullptr;
      if (!fit || !fit->is_object() || fit->value("quality", std::string()) != "poor") continue;
      std::ostringstream line;
      line << result.value("channel", std::string("?")) << " (reduced chi^2 " << fit->value("reduced_chi2", 0.0) << ")";
      context.poor_fits.push_back(line.str());
    }
  return context;
}

std::optional<double> accel_noise_bandwidth_from_data(const noise::NoiseModel& accel, std::optional<double> log_rate_hz) {
  if (!log_rate_hz) return std::nullopt;
  const double nyquist = *log_rate_hz / 2.0;
  if (accel.low_pass) return std::min(nyquist, std::numbers::pi / 2.0 * accel.low_pass->bandwidth.value);
  return nyquist;
}

const noise::NoiseModel& find_channel(const std::vector<noise::NoiseModel>& models, const std::string& channel,
                                      const std::string& source) {
  std::string present;
  for (const auto& model : models) {
    if (model.channel == channel) return model;
    present += (present.empty() ? "" : ", ") + model.channel;
  }
  throw InputError(source, 0, 0, "no channel '" + channel + "' in the noise fit (it has: " + present + ")");
}

std::vector<PlacementGroup> parse_placement_results(std::string_view text, const std::string& source) {
  const json document = parse(text, source);
  const json& groups = member(document, "groups", "(root)", source);
  if (!groups.is_array() || groups.empty()) throw InputError(source, 0, 0, "'groups' must be a non-empty array");
  double confidence = 0.95;
  if (document.contains("confidence")) confidence = number(document["confidence"], "confidence", source);
  if (!(confidence > 0.0 && confidence < 1.0)) throw InputError(source, 0, 0, "'confidence' must be in (0, 1)");
  const double z = boost::math::quantile(boost::math::normal(), 0.5 + confidence / 2.0);
  std::vector<PlacementGroup> out;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const std::string where = "groups[" + std::to_string(i) + "]";
    const json& group = groups[i];
    PlacementGroup g;
    // A placement-compare group's "name" carries its placement and conditions ("E (motor disabled)"); files
    // without it name the placement in "position".
    g.position = group.contains("name") ? text_of(group["name"], where + ".name", source)
                                        : text_of(member(group, "position", where, source), where + ".position", source);
    g.motor = group.contains("motor") ? text_of(group["motor"], where + ".motor", source) : "";
    g.label = group.contains("label") ? text_of(group["label"], where + ".label", source) : "";
    g.pooled_std = number(member(group, "pooled_std", where, source), where + ".pooled_std", source);
    if (!(g.pooled_std > 0.0 && std::isfinite(g.pooled_std)))
      throw InputError(source, 0, 0, "'" + where + ".pooled_std' must be a positive finite angle std (deg)");
    if (const auto ci = group.find("pooled_std_ci"); ci != group.end() && !ci->is_null()) {
      if (!ci->is_array() || ci->size() != 2)
        throw InputError(source, 0, 0, "'" + where + ".pooled_std_ci' must be [low, high]");
      g.ci_low = number((*ci)[0], where + ".pooled_std_ci[0]", source);
      g.ci_high = number((*ci)[1], where + ".pooled_std_ci[1]", source);
      if (!(*g.ci_low >= 0.0 && *g.ci_low <= g.pooled_std && g.pooled_std <= *g.ci_high && std::isfinite(*g.ci_high)))
        throw InputError(source, 0, 0, "'" + where + ".pooled_std_ci' must be [low, high] with 0 <= low <= pooled_std " +
                                           "<= high, finite");
      g.pooled_std_sigma = (*g.ci_high - *g.ci_low) / (2.0 * z);
    }
    out.push_back(std::move(g));
  }
  return out;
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
      << "// Date: " << comment_text(info.date) << "\n"
      << "// Source: " << comment_text(info.source) << "\n"
      << "// Units: angle in deg, rate in deg/s, dt in s (the library's getAngle(newAngle, newRate, dt)).\n"
      << "#ifndef " << guard << "\n#define " << guard << "\n";
  for (const auto& entry : entries) {
    const KalmanTuning& t = entry.tuning;
    const std::string& p = entry.prefix;
    out << std::setprecision(6) << "\n";
    if (!entry.description.empty()) out << "// " << comment_text(entry.description) << "\n";
    out << "// Loop: dt = " << t.dt << " s (" << 1.0 / t.dt << " Hz). Q_bias from " << comment_text(t.q_bias_basis)
        << "; R_measure from " << comment_text(t.r_measure_basis) << ".\n"
        << "// Predicted steady state: angle std " << t.steady_state.angle_std << " deg, bias std "
        << t.steady_state.bias_std << " deg/s, gain [" << t.steady_state.gain[0] << ", " << t.steady_state.gain[1]
        << "], accelerometer-path bandwidth " << t.steady_state.bandwidth_hz << " Hz.\n"
        << "// The library defaults (0.001, 0.003, 0.03) would give an angle error std of "
        << t.defaults_comparison.angle_error_std << " deg on this sensor.\n"
        << std::setprecision(9)
        << "#define " << p << "_Q_ANGLE " << t.constants.q_angle << "f   // deg^2/s: gyro angle random walk\n"
        << "#define " << p << "_Q_BIAS " << t.constants.q_bias << "f    // (deg/s)^2/s: gyro bias drift\n"
        << "#define " << p << "_R_MEASURE " << t.constants.r_measure
        << "f // deg^2: accelerometer-angle variance per sample\n"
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
