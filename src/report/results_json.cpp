#include "imutk/report/placement_report.hpp"

#include <boost/math/distributions/normal.hpp>

#include <cmath>

#include "imutk/core/json_input.hpp"
#include "utc.hpp"

namespace imutk::report {
namespace {

using Json = nlohmann::ordered_json;

Json interval(const stats::Interval& i) { return Json::array({i.lo, i.hi}); }

Json f_test(const stats::FTest& f, const std::string& method, const std::string& observations) {
  return Json{{"method", method}, {"observations", observations}, {"statistic", f.statistic}, {"df1", f.df1},
              {"df2", f.df2}, {"p", f.p}};
}

Json comparison(const stats::StdComparison& c) {
  return Json{{"a", c.a}, {"b", c.b}, {"mean_of_stds_a", c.std_a}, {"mean_of_stds_b", c.std_b},
              {"std_ratio", c.ratio}, {"std_ratio_ci", interval(c.ratio_ci)}, {"welch_t", c.welch.t},
              {"welch_dof", c.welch.dof}, {"p", c.welch.p}, {"p_holm", c.p_holm}, {"significant", c.significant}};
}

Json check(const stats::PublishedCheck& c) {
  return Json{{"published", c.published}, {"decimals", c.decimals}, {"recomputed", c.recomputed},
              {"difference", c.difference}, {"tolerance", c.tolerance}, {"supported", c.supported}};
}

Json oadev_points(const allan::AllanCurve& curve) {
  Json points = Json::array();
  for (const auto& p : curve.points)
    points.push_back({{"m", p.m}, {"tau", p.tau}, {"dev", p.dev}, {"lo", p.lo}, {"hi", p.hi}, {"n", p.n}});
  return points;
}

Json conditions(const std::vector<stats::Condition>& list) {
  Json out = Json::object();
  for (const auto& c : list) out[c.factor] = c.level;
  return out;
}

Json f_tests(const stats::AcrossPlacements& across) {
  return {{"primary", f_test(across.log_std_anova, "one-way ANOVA F",
                             "log of each recording's std (recordings are the replicates)")},
          {"brown_forsythe_on_log_stds",
           f_test(across.brown_forsythe_on_log_stds, "Brown-Forsythe (Levene, median-centred)",
                  "log of each recording's std: checks the primary ANOVA's equal-spread assumption")},
          {"sample_level_brown_forsythe",
           f_test(across.sample_level_brown_forsythe, "Brown-Forsythe (Levene, median-centred)",
                  "every sample minus its recording's mean; pseudo-replicated (autocorrelated samples), contrast only")}};
}

Json ranking(const std::vector<stats::RankEntry>& entries) {
  Json out = Json::array();
  for (const auto& r : entries)
    out.push_back({{"rank", r.rank}, {"group", r.group}, {"mean_of_stds", r.mean_of_stds},
                   {"pooled_std", r.pooled_std}, {"significantly_quieter_than", r.significantly_quieter_than},
                   {"not_distinguishable_from", r.not_distinguishable_from}});
  return out;
}

// The 1-sigma of a two-sided interval at `confidence` (normal approximation).
double sigma_of(const Interval& interval, double confidence) {
  const double z = boost::math::quantile(boost::math::normal(), 0.5 + confidence / 2.0);
  return (interval.hi - interval.lo) / (2.0 * z);
}

std::optional<Interval> interval_at(const json_input::Node& group, const char* key) {
  const auto ci = group.find(key);
  if (!ci) return std::nullopt;
  if (!ci->value().is_array() || ci->value().size() != 2) ci->fail("must be [low, high]");
  return Interval{(*ci)[0].number(), (*ci)[1].number()};
}

// The group's identity by one rule: the placement ("placement", else "position") with the conditions its name
// carries, those not at their reference level. The reference is the factor's first level in "design" (files from
// placement-compare) or else the first group's level: files of the previous release and hand-written ones give
// the motor state of every group in "motor" and name only the other states ("E (motor disabled)").
GroupId group_id(const json_input::Node& group, const json_input::Node& root, const json_input::Node& first,
                 int version) {
  GroupId id{group.has("placement") ? group.at("placement").string() : group.at("position").string(),
             group.string_or("label", ""),
             {}};
  const auto design = root.find("design");
  const auto conditions = group.find("conditions");
  if (design && conditions) {
    const json_input::Node factors = design->at("factors");
    for (std::size_t f = 0; f < factors.size(); ++f) {
      const json_input::Node factor = factors[f];
      const std::string name = factor.at("name").string();
      const auto level = conditions->find(name);
      if (!level || level->string() == factor.at("levels")[0].string()) continue;
      id.conditions.push_back({name, level->string()});
    }
  } else if (const std::string motor = version < 2 ? group.string_or("motor", "") : "";
             motor != (version < 2 ? first.string_or("motor", "") : "")) {
    id.conditions.push_back({"motor", motor});  // the legacy key, migrated to the condition it is
  }
  return id;
}

}  // namespace

PlacementResults read_placement_results(std::string_view text, const std::string& source) {
  return json_input::read(text, source, [](const json_input::Node& root) {
    const int version = json_input::schema_version(root, placement_results_schema_version, "placement results");
    PlacementResults out;
    out.confidence = root.number_or("confidence", 0.95);
    if (!(out.confidence > 0.0 && out.confidence < 1.0)) root.at("confidence").fail("must be in (0, 1)");
    const json_input::Node groups = root.at("groups");
    if (groups.size() == 0) groups.fail("must be a non-empty array");
    for (std::size_t i = 0; i < groups.size(); ++i) {
      const json_input::Node group = groups[i];
      PlacementNoise noise;
      noise.group = group_id(group, root, groups[0], version);
      noise.angle_std.value = group.at("pooled_std").number();
      noise.angle_std.units = "deg";
      const double value = noise.angle_std.value;
      if (!(value > 0.0 && std::isfinite(value)))
        group.at("pooled_std").fail("must be a positive finite angle std (deg)");
      const auto chi_squared = interval_at(group, "pooled_std_ci");
      const auto bootstrap = interval_at(group, "pooled_std_bootstrap_ci");
      if (chi_squared && !(chi_squared->lo >= 0.0 && chi_squared->lo <= value && value <= chi_squared->hi &&
                           std::isfinite(chi_squared->hi)))
        group.at("pooled_std_ci").fail("must be [low, high] with 0 <= low <= pooled_std <= high, finite");
      // A percentile bootstrap interval of a skewed statistic need not contain the estimate (at a low --confidence
      // it often does not), so only its order is checked.
      if (bootstrap && !(bootstrap->lo >= 0.0 && bootstrap->lo <= bootstrap->hi && std::isfinite(bootstrap->hi)))
        group.at("pooled_std_bootstrap_ci").fail("must be [low, high] with 0 <= low <= high, finite");
      if (bootstrap || chi_squared)
        noise.angle_std.sigma = sigma_of(bootstrap ? *bootstrap : *chi_squared, out.confidence);
      out.groups.push_back(std::move(noise));
    }
    return out;
  });
}

std::vector<PlacementNoise> placement_noise(const stats::PlacementStats& stats) {
  std::vector<PlacementNoise> out;
  for (const auto& g : stats.groups)
    out.push_back({g.id,
                   {g.pooled.value, sigma_of(g.pooled_std_bootstrap, stats.confidence), "deg"}});
  return out;
}

// One function: results.json laid out key by key in the order it is written, so the format reads top to bottom.
nlohmann::ordered_json placement_results(const stats::PlacementSet& set, const stats::PlacementStats& stats,
                                         const std::vector<stats::Recommendation>& recommendations,
                                         const Provenance& provenance) {
  Json out;
  out["schema_version"] = placement_results_schema_version;
  out["name"] = stats.name;
  out["signal"] = {{"name", stats.signal_name}, {"units", stats.units}};
  Json factors = Json::array();
  for (const auto& f : set.manifest.factors) factors.push_back({{"name", f.name}, {"levels", f.levels}});
  out["design"] = {{"factors", factors}, {"paired", set.manifest.paired}};
  out["confidence"] = stats.confidence;
  Json recommended = Json::array();
  for (const auto& r : recommendations) {
    Json candidates = Json::array();
    for (const auto& c : r.candidates) {
      Json candidate = {{"group", c.group}, {"value", c.value}, {"probability_best", c.probability_best}};
      if (!c.summary.empty()) candidate["summary"] = c.summary;
      if (!c.measures.empty()) {
        Json measures = Json::object();
        for (const auto& [name, number] : c.measures) measures[name] = number;
        candidate["measures"] = measures;
      }
      candidates.push_back(candidate);
    }
    recommended.push_back({{"at", conditions(r.at)}, {"criterion", r.criterion}, {"criterion_key", r.criterion_key},
                           {"best", r.candidates.empty() ? "" : r.candidates.front().group},
                           {"candidates", candidates}, {"indistinguishable_from_best", r.indistinguishable},
                           {"indistinguishable_rule", r.indistinguishable_rule}, {"resamples", r.resamples},
                           {"resampled", r.resampled}});
    if (!r.ranking_rule.empty()) recommended.back()["ranking_rule"] = r.ranking_rule;
  }
  out["recommendation"] = recommended;
  Json groups = Json::array();
  for (std::size_t g = 0; g < stats.groups.size(); ++g) {
    const auto& group = stats.groups[g];
    Json recordings = Json::array();
    for (const auto& r : group.recordings)
      recordings.push_back({{"source", r.source}, {"entry", r.where}, {"n", r.samples}, {"rate_hz", r.rate_hz},
                            {"duration_s", r.duration_s}, {"mean", r.mean}, {"std", r.std},
                            {"rms_about_mean", r.rms_about_mean}, {"min", r.min}, {"max", r.max},
                            {"drift_slope_per_s", r.drift_slope}, {"drift_slope_stderr", r.drift_slope_stderr},
                            {"oadev", oadev_points(r.oadev)}});
    Json quality = Json::array();
    for (const auto& q : group.quality)
      quality.push_back({{"entry", q.where}, {"source", q.source}, {"issue", stats::to_string(q.kind)},
                         {"samples", q.samples}, {"count", q.count}, {"detail", q.detail}});
    Json excluded = Json::array();
    if (set.groups.size() == stats.groups.size())
      for (const auto& x : set.groups[g].excluded)
        excluded.push_back({{"entry", x.where}, {"source", x.source}, {"reason", x.reason}});
    Json position = group.position_m ? Json::array({(*group.position_m)[0], (*group.position_m)[1],
                                                    (*group.position_m)[2]})
                                     : Json(nullptr);
    // "position" and "label" stay for readers of earlier files (qr-tune --placements): the placement's name and
    // its description.
    Json entry{{"name", group.name}, {"placement", group.placement}, {"position_m", position},
               {"description", group.description}, {"conditions", conditions(group.conditions)},
               {"position", group.placement}, {"label", group.description}, {"quality", quality},
               {"excluded", excluded},
               {"recordings", recordings}, {"mean_of_means", group.mean_of_means},
               {"mean_of_stds", group.mean_of_stds}, {"pooled_std", group.pooled.value},
               {"pooled_std_dof", group.pooled.dof}, {"pooled_std_ci", interval(group.pooled.ci)},
               {"pooled_std_ci_method", "chi-squared on the pooled dof (samples treated as independent)"},
               {"pooled_std_bootstrap_ci", interval(group.pooled_std_bootstrap)},
               {"between_recording_std_of_mean", group.between_recording_std_of_mean},
               {"mean_stderr", group.mean_stderr}};
    Json oadev = Json::array();
    for (const auto& p : group.oadev) oadev.push_back({{"m", p.m}, {"tau", p.tau}, {"dev", p.dev}});
    entry["oadev"] = oadev;
    if (set.groups.size() == stats.groups.size() && set.groups[g].published) {
      Json published = Json::object();
      if (group.published_std) published["std"] = check(*group.published_std);
      if (group.published_mean) published["mean"] = check(*group.published_mean);
      entry["published"] = published;
    }
    entry["mismatch"] = group.mismatches();
    groups.push_back(entry);
  }
  out["groups"] = groups;

  Json across = Json::array();
  for (const auto& a : stats.across) {
    Json pairwise = Json::array();
    for (const auto& c : a.pairwise) pairwise.push_back(comparison(c));
    Json entry{{"at", conditions(a.at)}, {"groups", a.groups}};
    entry.update(f_tests(a));
    entry["pairwise"] = {{"method", "Welch t test on log per-recording std, Holm-adjusted over these pairs"},
                         {"alpha", 1.0 - stats.confidence}, {"comparisons", pairwise}};
    entry["ranking"] = ranking(a.ranking);
    across.push_back(entry);
  }
  Json paired = Json::array();
  for (const auto& m : stats.paired)
    paired.push_back({{"factor", m.factor}, {"placement", m.placement}, {"others", conditions(m.others)},
                      {"level_a", m.level_a}, {"level_b", m.level_b}, {"std", comparison(m.std_effect)},
                      {"mean_shift", {{"difference", m.mean_shift.difference},
                                      {"ci", interval(m.mean_shift.ci)}, {"p", m.mean_shift.p}}}});
  out["tests"] = {{"across_placements", across}, {"paired", paired}};
  out["findings"] = placement_findings(stats);

  Json files = Json::array();
  for (const auto& group : set.manifest.groups)
    for (const auto& r : group.recordings)
      files.push_back({{"entry", r.where},
                       {"file", r.file},
                       {"variable_or_column", r.variable_or_column()},
                       {"excluded", r.excluded}});
  out["provenance"] = {{"manifest", provenance.manifest}, {"source", set.manifest.source},
                       {"migration", set.manifest.migration},
                       {"tool", provenance.tool_version}, {"command", provenance.command_line},
                       {"generated_utc", provenance.generated_utc.empty() ? utc_now() : provenance.generated_utc},
                       {"recordings", files}};
  return out;
}

}  // namespace imutk::report
