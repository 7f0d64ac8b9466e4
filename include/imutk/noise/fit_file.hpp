#pragma once
// The allan-variance JSON with --fit, the "noise fit" file that qr-tune and balance-sim read: its one writer and its
// one reader. It is the Allan curve file (allan/curve_file.hpp: "input" and per result the curve) with, beside each
// adev/oadev curve, "noise": {...} (analysis.hpp's to_json). schema_version 1; a file without schema_version is
// version 1 (core/json_input.hpp).
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "imutk/allan/curve_file.hpp"
#include "imutk/allan/deviation.hpp"
#include "imutk/io/log.hpp"
#include "imutk/noise/analysis.hpp"
#include "imutk/noise/model.hpp"

namespace imutk::noise {

inline constexpr int fit_file_schema_version = 1;

// What the file says about the log the curves came from (allan/curve_file.hpp).
using FitFileInput = allan::CurveFileInput;

// What a consumer needs from each channel's fit beyond its model (issue 10's fields), to judge the fit:
// results[].noise.fit.{quality, p_value, reduced_chi2, terms_tried, dropped[].{term, why}},
// results[].noise.upper_bounds.{N, K} and results[].noise.allan_minimum. Keys that files of the previous release
// lack keep the defaults below; a key that is present must have the right type (InputError naming it).
struct FitFileChannel {
  std::string channel;
  bool good = true;  // quality "good"; a file without "quality" states no judgement
  double p_value = 1.0, reduced_chi2 = 0.0;
  std::optional<TermSet> terms_tried;
  std::vector<DroppedTerm> dropped;
  std::map<Term, UpperBound> upper_bounds;  // by term (N, K)
  std::optional<AllanMinimum> allan_minimum;
};

// One result's "noise". Typed: the parts its consumers read, the model (results[].noise.fit.{Q,N,B,K,R}.{value,
// sigma,units}, absent terms std::nullopt; GM and GM2 {sigma, correlation_time}, LP {bandwidth, sample_interval}, SIN
// lines; units from results[].units or results[].noise.units) and the fit's context. Carried as JSON: the whole
// subtree as written (analysis.hpp's to_json: slope method, model average, GMWM, spectrum, datasheet rows, converted
// units, Kalibr densities), which is what the file holds; read back, it is the subtree after its keys were checked.
struct FitFileNoise {
  NoiseModel model;
  FitFileChannel fit;
  nlohmann::ordered_json json;
};
// From the analysis, as allan-variance writes it: the JSON and the typed parts read from the same analysis.
[[nodiscard]] FitFileNoise fit_file_noise(const ChannelNoise& noise);

struct FitFileResult {
  allan::AllanCurve curve;            // rate_hz is the input's
  std::string noise_id;               // the identification rule's name
  std::optional<FitFileNoise> noise;  // with --fit; a file read as a noise fit has it on every result
};
[[nodiscard]] FitFileResult fit_file_result(const allan::AllanCurve& curve, const std::string& noise_id,
                                            const std::optional<ChannelNoise>& noise);

struct NoiseFitContext {
  std::optional<double> log_rate_hz;   // input.rate_hz when positive
  std::vector<FitFileChannel> channels;  // one per result
  // The channels whose fit is poor with their reduced chi^2: "gx (reduced chi^2 8.4)"; among `names` when given.
  [[nodiscard]] std::vector<std::string> poor_fits(const std::vector<std::string>& names = {}) const;
  // The channel's fit quality as the files write it: "gx: good fit (reduced chi^2 1.1, p = 0.41)".
  [[nodiscard]] std::string quality(const std::string& channel) const;
};

// The file, one type for its writer (to_json) and its reader (read_fit_file): the input and per result the curve
// as written (so the round trip covers them) and the noise fit.
struct FitFile {
  FitFileInput input;         // keys absent from files of the previous release keep their defaults
  double confidence = 0.683;  // results[0].confidence
  std::vector<FitFileResult> results;
  // The results' models and the fit's context, in result order (results without "noise" are left out).
  [[nodiscard]] std::vector<NoiseModel> models() const;
  [[nodiscard]] NoiseFitContext context() const;
};

[[nodiscard]] nlohmann::ordered_json to_json(const FitFile& file);
// Every result must have "noise" (a file without --fit is not a noise fit), and every object under it may hold only
// the keys its writer writes there, so an unknown key at any depth is refused with its path. Throws InputError
// naming `source`, the line and column of malformed JSON, or the missing / mistyped / unknown key.
[[nodiscard]] FitFile read_fit_file(std::string_view text, const std::string& source);

// The channel of that name; throws InputError listing the channels present when it is missing.
const NoiseModel& find_channel(const std::vector<NoiseModel>& models, const std::string& channel,
                               const std::string& source);

}  // namespace imutk::noise
