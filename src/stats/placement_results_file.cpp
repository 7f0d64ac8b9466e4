#include "imutk/stats/placement_results_file.hpp"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>

#include "imutk/core/json_input.hpp"
#include "imutk/stats/manifest.hpp"
#include "imutk/stats/placement_set.hpp"
#include "placement_results_file_keys.hpp"

namespace imutk::stats {
namespace {

using Json = nlohmann::ordered_json;
using json_input::Node;
using json_keys::absent;
using json_keys::keyed;
namespace K = results_keys;

// The method texts are written for the reader of the file; they follow from the analysis, so they are not read back.
constexpr const char* kPooledCiMethod = "chi-squared on the pooled dof (samples treated as independent)";
constexpr const char* kPairwiseMethod = "Welch t test on log per-recording std, Holm-adjusted over these pairs";
constexpr const char* kFMethod = "one-way ANOVA F";
constexpr const char* kBrownForsythe = "Brown-Forsythe (Levene, median-centred)";

Json interval(const Interval& i) { return Json::array({i.lo, i.hi}); }

Json conditions(const std::vector<Condition>& list) {
  Json out = Json::object();
  for (const auto& c : list) out[c.factor] = c.level;
  return out;
}

Json f_test(const FTest& f, const std::string& method, const std::string& observations) {
  return keyed<K::f_test>({{"method", method},
                           {"observations", observations},
                           {"statistic", f.statistic},
                           {"df1", f.df1},
                           {"df2", f.df2},
                           {"p", f.p}});
}

Json comparison(const StdComparison& c) {
  return keyed<K::comparison>({{"a", c.a},
                               {"b", c.b},
                               {"mean_of_stds_a", c.std_a},
                               {"mean_of_stds_b", c.std_b},
                               {"std_ratio", c.ratio},
                               {"std_ratio_ci", interval(c.ratio_ci)},
                               {"welch_t", c.welch.t},
                               {"welch_dof", c.welch.dof},
                               {"p", c.welch.p},
                               {"p_holm", c.p_holm},
                               {"significant", c.significant}});
}

Json check(const PublishedCheck& c) {
  return keyed<K::check>({{"published", c.published},
                          {"decimals", c.decimals},
                          {"recomputed", c.recomputed},
                          {"difference", c.difference},
                          {"tolerance", c.tolerance},
                          {"supported", c.supported}});
}

Json recommendation_json(const Recommendation& r) {
  Json candidates = Json::array();
  for (const auto& c : r.candidates) {
    Json measures = Json::object();
    for (const auto& [name, number] : c.measures) measures[name] = number;
    candidates.push_back(keyed<K::candidate>({{"group", c.group},
                                              {"value", c.value},
                                              {"probability_best", c.probability_best},
                                              {"summary", c.summary.empty() ? absent() : Json(c.summary)},
                                              {"measures", c.measures.empty() ? absent() : measures}}));
  }
  return keyed<K::recommendation>({{"at", conditions(r.at)},
                                   {"criterion", r.criterion},
                                   {"criterion_key", r.criterion_key},
                                   {"best", r.candidates.empty() ? "" : r.candidates.front().group},
                                   {"candidates", candidates},
                                   {"indistinguishable_from_best", r.indistinguishable},
                                   {"indistinguishable_rule", r.indistinguishable_rule},
                                   {"resamples", r.resamples},
                                   {"resampled", r.resampled},
                                   {"ranking_rule", r.ranking_rule.empty() ? absent() : Json(r.ranking_rule)}});
}

Json recording_json(const RecordingStats& r) {
  Json oadev = Json::array();
  for (const auto& p : r.oadev.points)
    oadev.push_back(keyed<K::recording_point>(
        {{"m", p.m}, {"tau", p.tau}, {"dev", p.dev}, {"lo", p.lo}, {"hi", p.hi}, {"n", p.n}}));
  return keyed<K::recording>({{"source", r.source},
                              {"entry", r.where},
                              {"n", r.samples},
                              {"rate_hz", r.rate_hz},
                              {"duration_s", r.duration_s},
                              {"mean", r.mean},
                              {"std", r.std},
                              {"rms_about_mean", r.rms_about_mean},
                              {"min", r.min},
                              {"max", r.max},
                              {"drift_slope_per_s", r.drift_slope},
                              {"drift_slope_stderr", r.drift_slope_stderr},
                              {"oadev", oadev}});
}

// One function: a group's keys in the order they are written, the reader's order.
Json group_json(const ResultsGroup& entry) {
  const GroupStats& group = entry.stats;
  Json recordings = Json::array();
  for (const auto& r : group.recordings) recordings.push_back(recording_json(r));
  Json quality = Json::array();
  for (const auto& q : group.quality)
    quality.push_back(keyed<K::quality>({{"entry", q.where},
                                         {"source", q.source},
                                         {"issue", to_string(q.kind)},
                                         {"samples", q.samples},
                                         {"count", q.count},
                                         {"detail", q.detail}}));
  Json excluded = Json::array();
  for (const auto& x : entry.excluded)
    excluded.push_back(keyed<K::excluded>({{"entry", x.where}, {"source", x.source}, {"reason", x.reason}}));
  const Json position = group.position_m
                            ? Json::array({(*group.position_m)[0], (*group.position_m)[1], (*group.position_m)[2]})
                            : Json(nullptr);
  Json oadev = Json::array();
  for (const auto& p : group.oadev)
    oadev.push_back(keyed<K::group_point>({{"m", p.m}, {"tau", p.tau}, {"dev", p.dev}}));
  const Json published =
      keyed<K::published>({{"std", group.published_std ? check(*group.published_std) : absent()},
                           {"mean", group.published_mean ? check(*group.published_mean) : absent()}});
  // "position" and "label" stay for readers of earlier files (qr-tune --placements): the placement's name and its
  // description.
  return keyed<K::group>({{"name", group.name},
                          {"placement", group.placement},
                          {"position_m", position},
                          {"description", group.description},
                          {"conditions", conditions(group.conditions)},
                          {"position", group.placement},
                          {"label", group.description},
                          {"quality", quality},
                          {"excluded", excluded},
                          {"recordings", recordings},
                          {"mean_of_means", group.mean_of_means},
                          {"mean_of_stds", group.mean_of_stds},
                          {"pooled_std", group.pooled.value},
                          {"pooled_std_dof", group.pooled.dof},
                          {"pooled_std_ci", interval(group.pooled.ci)},
                          {"pooled_std_ci_method", kPooledCiMethod},
                          {"pooled_std_bootstrap_ci", interval(group.pooled_std_bootstrap)},
                          {"between_recording_std_of_mean", group.between_recording_std_of_mean},
                          {"mean_stderr", group.mean_stderr},
                          {"oadev", oadev},
                          {"published", entry.has_published ? published : absent()},
                          {"mismatch", group.mismatches()}});
}

Json across_json(const AcrossPlacements& a, double confidence) {
  Json pairwise = Json::array();
  for (const auto& c : a.pairwise) pairwise.push_back(comparison(c));
  Json ranking = Json::array();
  for (const auto& r : a.ranking)
    ranking.push_back(keyed<K::ranking>({{"rank", r.rank},
                                         {"group", r.group},
                                         {"mean_of_stds", r.mean_of_stds},
                                         {"pooled_std", r.pooled_std},
                                         {"significantly_quieter_than", r.significantly_quieter_than},
                                         {"not_distinguishable_from", r.not_distinguishable_from}}));
  return keyed<K::across>(
      {{"at", conditions(a.at)},
       {"groups", a.groups},
       {"primary", f_test(a.log_std_anova, kFMethod, "log of each recording's std (recordings are the replicates)")},
       {"brown_forsythe_on_log_stds",
        f_test(a.brown_forsythe_on_log_stds, kBrownForsythe,
               "log of each recording's std: checks the primary ANOVA's equal-spread assumption")},
       {"sample_level_brown_forsythe",
        f_test(a.sample_level_brown_forsythe, kBrownForsythe,
               "every sample minus its recording's mean; pseudo-replicated (autocorrelated samples), contrast only")},
       {"pairwise",
        keyed<K::pairwise>({{"method", kPairwiseMethod}, {"alpha", 1.0 - confidence}, {"comparisons", pairwise}})},
       {"ranking", ranking}});
}

Json paired_json(const PairedComparison& m) {
  return keyed<K::paired>({{"factor", m.factor},
                           {"placement", m.placement},
                           {"others", conditions(m.others)},
                           {"level_a", m.level_a},
                           {"level_b", m.level_b},
                           {"std", comparison(m.std_effect)},
                           {"mean_shift", keyed<K::mean_shift>({{"difference", m.mean_shift.difference},
                                                                {"ci", interval(m.mean_shift.ci)},
                                                                {"p", m.mean_shift.p}})}});
}

// --- reading ---------------------------------------------------------------------------------------------------

Interval interval_from(const Node& node) {
  if (node.size() != 2) node.fail("must be [low, high]");
  return {node[0].number(), node[1].number()};
}

std::vector<std::string> factor_names(const std::vector<Factor>& factors) {
  std::vector<std::string> names;
  for (const auto& f : factors) names.push_back(f.name);
  return names;
}

// In the file's order, which is the writer's (the design's factor order); every key must be a design factor.
std::vector<Condition> conditions_from(const Node& node, const std::vector<Factor>& factors) {
  node.only_keys(factor_names(factors));
  std::vector<Condition> out;
  for (const auto& [factor, level] : node.members()) out.push_back({factor, level.string()});
  return out;
}

FTest f_test_from(const Node& node) {
  node.only_keys(K::f_test);
  (void)node.at("method").string();
  (void)node.at("observations").string();
  return {node.at("statistic").number(), node.at("df1").number(), node.at("df2").number(), node.at("p").number()};
}

StdComparison comparison_from(const Node& node) {
  node.only_keys(K::comparison);
  StdComparison c;
  c.a = node.at("a").string();
  c.b = node.at("b").string();
  c.std_a = node.at("mean_of_stds_a").number();
  c.std_b = node.at("mean_of_stds_b").number();
  c.ratio = node.at("std_ratio").number();
  c.ratio_ci = interval_from(node.at("std_ratio_ci"));
  c.welch.t = node.at("welch_t").number();
  c.welch.dof = node.at("welch_dof").number();
  c.welch.p = node.at("p").number();
  c.p_holm = node.at("p_holm").number();
  c.significant = node.at("significant").boolean();
  return c;
}

PublishedCheck check_from(const Node& node) {
  node.only_keys(K::check);
  return {node.at("published").number(),  static_cast<int>(node.at("decimals").count()),
          node.at("recomputed").number(), node.at("difference").number(),
          node.at("tolerance").number(),  node.at("supported").boolean()};
}

Recommendation recommendation_from(const Node& node, const std::vector<Factor>& factors) {
  node.only_keys(K::recommendation);
  Recommendation r;
  r.at = conditions_from(node.at("at"), factors);
  r.criterion = node.at("criterion").string();
  r.criterion_key = node.at("criterion_key").string();
  r.ranking_rule = node.string_or("ranking_rule", "");
  const Node candidates = node.at("candidates");
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const Node c = candidates[i];
    c.only_keys(K::candidate);
    Candidate candidate{c.at("group").string(),
                        c.at("value").number(),
                        c.at("probability_best").number(),
                        c.string_or("summary", ""),
                        {}};
    if (const auto measures = c.find("measures"))
      for (const auto& [name, value] : measures->members()) candidate.measures.emplace_back(name, value.number());
    r.candidates.push_back(std::move(candidate));
  }
  const std::string best = node.at("best").string();
  if (best != (r.candidates.empty() ? "" : r.candidates.front().group))
    node.at("best").fail("must name the first candidate");
  r.indistinguishable = node.at("indistinguishable_from_best").strings();
  r.indistinguishable_rule = node.at("indistinguishable_rule").string();
  r.resamples = node.at("resamples").count();
  r.resampled = node.at("resampled").string();
  return r;
}

QualityKind quality_kind_from(const Node& node) {
  const std::string name = node.string();
  for (const QualityKind kind : {QualityKind::spike, QualityKind::stuck, QualityKind::saturation,
                                 QualityKind::clock_gap, QualityKind::outlier_recording})
    if (name == to_string(kind)) return kind;
  node.fail("is not a quality issue (spike, stuck, saturation, clock_gap, outlier_recording)");
}

RecordingStats recording_from(const Node& node) {
  node.only_keys(K::recording);
  RecordingStats r;
  r.source = node.at("source").string();
  r.where = node.at("entry").string();
  r.samples = node.at("n").count();
  r.rate_hz = node.at("rate_hz").number();
  r.duration_s = node.at("duration_s").number();
  r.mean = node.at("mean").number();
  r.std = node.at("std").number();
  r.rms_about_mean = node.at("rms_about_mean").number();
  r.min = node.at("min").number();
  r.max = node.at("max").number();
  r.drift_slope = node.at("drift_slope_per_s").number();
  r.drift_slope_stderr = node.at("drift_slope_stderr").number();
  const Node oadev = node.at("oadev");
  for (std::size_t i = 0; i < oadev.size(); ++i) {
    const Node p = oadev[i];
    p.only_keys(K::recording_point);
    allan::AllanPoint point;
    point.m = static_cast<long>(p.at("m").count());
    point.tau = p.at("tau").number();
    point.dev = p.at("dev").number();
    point.lo = p.at("lo").number();
    point.hi = p.at("hi").number();
    point.n = static_cast<long>(p.at("n").count());
    r.oadev.points.push_back(point);
  }
  r.oadev.rate_hz = r.rate_hz;
  return r;
}

// One function: a group's keys in the order they are written, so the reader reads beside the writer.
ResultsGroup group_from(const Node& node, const std::vector<Factor>& factors) {
  node.only_keys(K::group);
  ResultsGroup out;
  GroupStats& g = out.stats;
  g.placement = node.at("placement").string();
  g.description = node.at("description").string();
  if (const auto position = node.find("position_m")) {
    const std::vector<double> xyz = position->numbers();
    if (xyz.size() != 3) position->fail("must be [x, y, z] in metres, or null");
    g.position_m = std::array<double, 3>{xyz[0], xyz[1], xyz[2]};
  }
  g.conditions = conditions_from(node.at("conditions"), factors);
  Manifest design;
  design.factors = factors;
  GroupEntry identity;
  identity.placement = g.placement;
  identity.description = g.description;
  identity.conditions = g.conditions;
  g.id = group_id(design, identity);
  g.name = node.at("name").string();
  if (g.name != qualified_name(g.id)) node.at("name").fail("is not the group's name '" + qualified_name(g.id) + "'");
  if (node.at("position").string() != g.placement) node.at("position").fail("must repeat 'placement'");
  if (node.at("label").string() != g.description) node.at("label").fail("must repeat 'description'");
  const Node quality = node.at("quality");
  for (std::size_t i = 0; i < quality.size(); ++i) {
    const Node q = quality[i];
    q.only_keys(K::quality);
    QualityFlag flag{q.at("entry").string(), q.at("source").string(), quality_kind_from(q.at("issue")), {},
                     q.at("count").count(),  q.at("detail").string()};
    const Node samples = q.at("samples");
    for (std::size_t s = 0; s < samples.size(); ++s) flag.samples.push_back(samples[s].count());
    g.quality.push_back(std::move(flag));
  }
  const Node excluded = node.at("excluded");
  for (std::size_t i = 0; i < excluded.size(); ++i) {
    const Node x = excluded[i];
    x.only_keys(K::excluded);
    out.excluded.push_back({x.at("entry").string(), x.at("source").string(), x.at("reason").string()});
  }
  const Node recordings = node.at("recordings");
  for (std::size_t i = 0; i < recordings.size(); ++i) g.recordings.push_back(recording_from(recordings[i]));
  g.mean_of_means = node.at("mean_of_means").number();
  g.mean_of_stds = node.at("mean_of_stds").number();
  g.pooled.value = node.at("pooled_std").number();
  g.pooled.dof = node.at("pooled_std_dof").number();
  g.pooled.ci = interval_from(node.at("pooled_std_ci"));
  (void)node.at("pooled_std_ci_method").string();
  g.pooled_std_bootstrap = interval_from(node.at("pooled_std_bootstrap_ci"));
  g.between_recording_std_of_mean = node.at("between_recording_std_of_mean").number();
  g.mean_stderr = node.at("mean_stderr").number();
  const Node oadev = node.at("oadev");
  for (std::size_t i = 0; i < oadev.size(); ++i) {
    const Node p = oadev[i];
    p.only_keys(K::group_point);
    g.oadev.push_back({static_cast<long>(p.at("m").count()), p.at("tau").number(), p.at("dev").number(), 0.0, 0.0});
  }
  if (const auto published = node.find("published")) {
    out.has_published = true;
    published->only_keys(K::published);
    if (const auto s = published->find("std")) g.published_std = check_from(*s);
    if (const auto m = published->find("mean")) g.published_mean = check_from(*m);
  }
  if (node.at("mismatch").strings() != g.mismatches())
    node.at("mismatch").fail("disagrees with the published checks' 'supported'");
  return out;
}

AcrossPlacements across_from(const Node& node, const std::vector<Factor>& factors) {
  node.only_keys(K::across);
  AcrossPlacements a;
  a.at = conditions_from(node.at("at"), factors);
  a.groups = node.at("groups").strings();
  a.log_std_anova = f_test_from(node.at("primary"));
  a.brown_forsythe_on_log_stds = f_test_from(node.at("brown_forsythe_on_log_stds"));
  a.sample_level_brown_forsythe = f_test_from(node.at("sample_level_brown_forsythe"));
  const Node pairwise = node.at("pairwise");
  pairwise.only_keys(K::pairwise);
  (void)pairwise.at("method").string();
  (void)pairwise.at("alpha").number();
  const Node comparisons = pairwise.at("comparisons");
  for (std::size_t i = 0; i < comparisons.size(); ++i) a.pairwise.push_back(comparison_from(comparisons[i]));
  const Node ranking = node.at("ranking");
  for (std::size_t i = 0; i < ranking.size(); ++i) {
    const Node r = ranking[i];
    r.only_keys(K::ranking);
    a.ranking.push_back({static_cast<int>(r.at("rank").count()), r.at("group").string(), r.at("mean_of_stds").number(),
                         r.at("pooled_std").number(), r.at("significantly_quieter_than").strings(),
                         r.at("not_distinguishable_from").strings()});
  }
  return a;
}

PairedComparison paired_from(const Node& node, const std::vector<Factor>& factors) {
  node.only_keys(K::paired);
  PairedComparison m;
  m.factor = node.at("factor").string();
  m.placement = node.at("placement").string();
  m.others = conditions_from(node.at("others"), factors);
  m.level_a = node.at("level_a").string();
  m.level_b = node.at("level_b").string();
  m.std_effect = comparison_from(node.at("std"));
  const Node shift = node.at("mean_shift");
  shift.only_keys(K::mean_shift);
  m.mean_shift.difference = shift.at("difference").number();
  m.mean_shift.ci = interval_from(shift.at("ci"));
  m.mean_shift.p = shift.at("p").number();
  return m;
}

ResultsProvenance provenance_from(const Node& node) {
  node.only_keys(K::provenance);
  ResultsProvenance p{node.at("manifest").string(),
                      node.at("source").string(),
                      node.at("migration").string(),
                      node.at("tool").string(),
                      node.at("command").string(),
                      node.at("generated_utc").string(),
                      {}};
  const Node recordings = node.at("recordings");
  for (std::size_t i = 0; i < recordings.size(); ++i) {
    const Node r = recordings[i];
    r.only_keys(K::provenance_recording);
    p.recordings.push_back({r.at("entry").string(), r.at("file").string(), r.at("variable_or_column").string(),
                            r.at("excluded").string()});
  }
  return p;
}

PlacementResultsFile file_from(const Node& root) {
  if (json_input::schema_version(root, placement_results_schema_version, "placement results") < 2)
    root.fail(
        "is a placement results file of version 1 (another layout): only its groups are read, by "
        "read_placement_results");
  root.only_keys(json_keys::names(K::root), json_keys::names(K::part_prefixes));
  PlacementResultsFile file;
  for (const auto& [key, value] : root.members())
    for (const std::string_view prefix : K::part_prefixes)
      if (key.rfind(prefix, 0) == 0) file.parts[key] = value.value();
  file.name = root.at("name").string();
  const Node signal = root.at("signal");
  signal.only_keys(K::signal);
  file.signal_name = signal.at("name").string();
  file.units = signal.at("units").string();
  const Node design = root.at("design");
  design.only_keys(K::design);
  const Node factors = design.at("factors");
  for (std::size_t i = 0; i < factors.size(); ++i) {
    factors[i].only_keys(K::factor);
    file.factors.push_back({factors[i].at("name").string(), factors[i].at("levels").strings()});
    if (file.factors.back().levels.empty()) factors[i].at("levels").fail("must name at least one level");
  }
  file.paired = design.at("paired").strings();
  file.confidence = root.at("confidence").number();
  if (!(file.confidence > 0.0 && file.confidence < 1.0)) root.at("confidence").fail("must be in (0, 1)");
  const Node recommendation = root.at("recommendation");
  for (std::size_t i = 0; i < recommendation.size(); ++i)
    file.recommendation.push_back(recommendation_from(recommendation[i], file.factors));
  const Node groups = root.at("groups");
  for (std::size_t i = 0; i < groups.size(); ++i) file.groups.push_back(group_from(groups[i], file.factors));
  const Node tests = root.at("tests");
  tests.only_keys(K::tests);
  const Node across = tests.at("across_placements");
  for (std::size_t i = 0; i < across.size(); ++i) file.across.push_back(across_from(across[i], file.factors));
  const Node paired = tests.at("paired");
  for (std::size_t i = 0; i < paired.size(); ++i) file.paired_tests.push_back(paired_from(paired[i], file.factors));
  file.findings = root.at("findings").strings();
  file.provenance = provenance_from(root.at("provenance"));
  return file;
}

// The 1-sigma of a two-sided interval at `confidence` (normal approximation).
double sigma_of(const Interval& interval, double confidence) {
  const double z = boost::math::quantile(boost::math::normal(), 0.5 + confidence / 2.0);
  return (interval.hi - interval.lo) / (2.0 * z);
}

std::optional<Interval> legacy_interval(const Node& group, const char* key) {
  const auto ci = group.find(key);
  if (!ci) return std::nullopt;
  return interval_from(*ci);
}

// Version 1 (files of the previous releases and hand-written ones): the group's identity by the rule of
// read_placement_results, the placement in "placement", else "position", and the reference level the design's
// first, else the first group's "motor" (the legacy key, migrated to the condition it is).
GroupId legacy_group_id(const Node& group, const Node& root, const Node& first) {
  GroupId id{group.has("placement") ? group.at("placement").string() : group.at("position").string(),
             group.string_or("label", ""),
             {}};
  const auto design = root.find("design");
  const auto conditions = group.find("conditions");
  if (design && conditions) {
    const Node factors = design->at("factors");
    for (std::size_t f = 0; f < factors.size(); ++f) {
      const Node factor = factors[f];
      const std::string name = factor.at("name").string();
      const auto level = conditions->find(name);
      if (!level || level->string() == factor.at("levels")[0].string()) continue;
      id.conditions.push_back({name, level->string()});
    }
  } else if (const std::string motor = group.string_or("motor", ""); motor != first.string_or("motor", "")) {
    id.conditions.push_back({"motor", motor});
  }
  return id;
}

struct GroupNumbers {
  const Node* where;
  double pooled_std;
  std::optional<Interval> chi_squared, bootstrap;
};

PlacementNoise checked_noise(GroupId id, const GroupNumbers& g, double confidence) {
  const double value = g.pooled_std;
  if (!(value > 0.0 && std::isfinite(value)))
    g.where->at("pooled_std").fail("must be a positive finite angle std (deg)");
  const auto& chi = g.chi_squared;
  const auto& boot = g.bootstrap;
  if (chi && !(chi->lo >= 0.0 && chi->lo <= value && value <= chi->hi && std::isfinite(chi->hi)))
    g.where->at("pooled_std_ci").fail("must be [low, high] with 0 <= low <= pooled_std <= high, finite");
  // A percentile bootstrap interval of a skewed statistic need not contain the estimate (at a low --confidence it
  // often does not), so only its order is checked.
  if (boot && !(boot->lo >= 0.0 && boot->lo <= boot->hi && std::isfinite(boot->hi)))
    g.where->at("pooled_std_bootstrap_ci").fail("must be [low, high] with 0 <= low <= high, finite");
  PlacementNoise noise{std::move(id), {value, 0.0, "deg"}};
  if (boot || chi) noise.angle_std.sigma = sigma_of(boot ? *boot : *chi, confidence);
  return noise;
}

PlacementResults legacy_results(const Node& root) {
  // Version 1 wrote the current keys and a few of older layouts; deeper levels of its files are not read.
  root.only_keys(json_keys::with(K::root, K::legacy_root_only));
  PlacementResults out;
  out.confidence = root.number_or("confidence", 0.95);
  if (!(out.confidence > 0.0 && out.confidence < 1.0)) root.at("confidence").fail("must be in (0, 1)");
  const Node groups = root.at("groups");
  if (groups.size() == 0) groups.fail("must be a non-empty array");
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const Node group = groups[i];
    group.only_keys(json_keys::with(K::group, K::legacy_group_only));
    const GroupNumbers numbers{&group, group.at("pooled_std").number(), legacy_interval(group, "pooled_std_ci"),
                               legacy_interval(group, "pooled_std_bootstrap_ci")};
    out.groups.push_back(checked_noise(legacy_group_id(group, root, groups[0]), numbers, out.confidence));
  }
  return out;
}

}  // namespace

PlacementResultsFile placement_results_file(const PlacementSet& set, const PlacementStats& stats,
                                            const std::vector<Recommendation>& recommendations,
                                            std::vector<std::string> findings, ResultsProvenance provenance) {
  PlacementResultsFile file;
  file.name = stats.name;
  file.signal_name = stats.signal_name;
  file.units = stats.units;
  file.factors = set.manifest.factors;
  file.paired = set.manifest.paired;
  file.confidence = stats.confidence;
  file.recommendation = recommendations;
  const bool same_groups = set.groups.size() == stats.groups.size();
  for (std::size_t g = 0; g < stats.groups.size(); ++g)
    file.groups.push_back({stats.groups[g], same_groups ? set.groups[g].excluded : std::vector<ExcludedRecording>{},
                           same_groups && set.groups[g].published.has_value()});
  file.across = stats.across;
  file.paired_tests = stats.paired;
  file.findings = std::move(findings);
  provenance.source = set.manifest.source;
  provenance.migration = set.manifest.migration;
  provenance.recordings.clear();
  for (const auto& group : set.manifest.groups)
    for (const auto& r : group.recordings)
      provenance.recordings.push_back({r.where, r.file, r.variable_or_column(), r.excluded});
  file.provenance = std::move(provenance);
  return file;
}

nlohmann::ordered_json to_json(const PlacementResultsFile& file) {
  Json factors = Json::array();
  for (const auto& f : file.factors) factors.push_back(keyed<K::factor>({{"name", f.name}, {"levels", f.levels}}));
  Json recommendation = Json::array();
  for (const auto& r : file.recommendation) recommendation.push_back(recommendation_json(r));
  Json groups = Json::array();
  for (const auto& g : file.groups) groups.push_back(group_json(g));
  Json across = Json::array();
  for (const auto& a : file.across) across.push_back(across_json(a, file.confidence));
  Json paired = Json::array();
  for (const auto& m : file.paired_tests) paired.push_back(paired_json(m));
  const ResultsProvenance& p = file.provenance;
  Json recordings = Json::array();
  for (const auto& r : p.recordings)
    recordings.push_back(keyed<K::provenance_recording>({{"entry", r.entry},
                                                         {"file", r.file},
                                                         {"variable_or_column", r.variable_or_column},
                                                         {"excluded", r.excluded}}));
  Json out = keyed<K::root>({{"schema_version", placement_results_schema_version},
                             {"name", file.name},
                             {"signal", keyed<K::signal>({{"name", file.signal_name}, {"units", file.units}})},
                             {"design", keyed<K::design>({{"factors", factors}, {"paired", file.paired}})},
                             {"confidence", file.confidence},
                             {"recommendation", recommendation},
                             {"groups", groups},
                             {"tests", keyed<K::tests>({{"across_placements", across}, {"paired", paired}})},
                             {"findings", file.findings},
                             {"provenance", keyed<K::provenance>({{"manifest", p.manifest},
                                                                  {"source", p.source},
                                                                  {"migration", p.migration},
                                                                  {"tool", p.tool},
                                                                  {"command", p.command},
                                                                  {"generated_utc", p.generated_utc},
                                                                  {"recordings", recordings}})}});
  for (const auto& [key, part] : file.parts.items()) out[key] = part;
  return out;
}

PlacementResultsFile read_placement_results_file(std::string_view text, const std::string& source) {
  return json_input::read(text, source, file_from);
}

PlacementResults read_placement_results(std::string_view text, const std::string& source) {
  return json_input::read(text, source, [](const Node& root) {
    if (json_input::schema_version(root, placement_results_schema_version, "placement results") < 2)
      return legacy_results(root);
    const PlacementResultsFile file = file_from(root);
    if (file.groups.empty()) root.at("groups").fail("must be a non-empty array");
    PlacementResults out;
    out.confidence = file.confidence;
    for (std::size_t i = 0; i < file.groups.size(); ++i) {
      const GroupStats& g = file.groups[i].stats;
      const Node where = root.at("groups")[i];
      out.groups.push_back(
          checked_noise(g.id, {&where, g.pooled.value, g.pooled.ci, g.pooled_std_bootstrap}, file.confidence));
    }
    return out;
  });
}

std::vector<PlacementNoise> placement_noise(const PlacementStats& stats) {
  std::vector<PlacementNoise> out;
  for (const auto& g : stats.groups)
    out.push_back({g.id, {g.pooled.value, sigma_of(g.pooled_std_bootstrap, stats.confidence), "deg"}});
  return out;
}

}  // namespace imutk::stats
