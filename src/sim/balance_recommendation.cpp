#include "imutk/sim/balance_recommendation.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "imutk/core/error.hpp"
#include "imutk/core/number_format.hpp"
#include "imutk/sim/balance_score.hpp"

namespace imutk::sim {
namespace {

using Score = BalanceScore;

std::string summary(const Score& s) {
  const std::string share = std::to_string(s.stayed_up) + " of " + std::to_string(s.runs) + " runs";
  if (s.stayed_up == s.runs)
    return "stayed up in all " + std::to_string(s.runs) + " runs, RMS tilt " +
           format_number(s.rms_tilt_up_deg, digits::ratio) + " deg";
  if (s.stayed_up == 0)
    return "fell in all " + std::to_string(s.runs) + " runs, mean time to fall " +
           format_number(s.mean_time_to_fall, digits::ratio) + " s";
  return "stayed up in " + share + ", RMS tilt while up " + format_number(s.rms_tilt_up_deg, digits::ratio) +
         " deg, mean time to fall " + format_number(s.mean_time_to_fall, digits::ratio) + " s";
}

std::string criterion_text(const BalancePrediction& p) {
  const ControllerSpec& c = p.controller;
  return "predicted balance (" + to_string(c.kind) + " controller at " + format_number(c.rate_hz) + " Hz, " +
         std::to_string(c.delay_samples) + (c.delay_samples == 1 ? " sample" : " samples") + " of delay, " +
         std::to_string(p.options.runs) + " simulated runs of " + format_number(p.options.duration) + " s)";
}

const GroupPrediction& find(const BalancePrediction& prediction, const std::string& name) {
  for (const GroupPrediction& g : prediction.groups)
    if (qualified_name(g.scenario.group) == name) return g;
  throw UsageError("--criterion balance: placement " + name + " was not simulated");
}

// The simulated placements of one comparison, each with the same number of runs (the bootstrap pairs them).
std::vector<const GroupPrediction*> compared_groups(const BalancePrediction& prediction,
                                                    const stats::AcrossPlacements& across) {
  std::vector<const GroupPrediction*> groups;
  for (const auto& name : across.groups) groups.push_back(&find(prediction, name));
  const std::size_t runs = groups.front()->outcomes.size();
  for (const GroupPrediction* g : groups)
    if (g->outcomes.size() != runs || runs == 0)
      throw UsageError("--criterion balance: the placements were not simulated with the same number of runs");
  return groups;
}

struct BootstrapTally {
  std::vector<double> wins;                // per placement: resamples it ranked first in (ties share one)
  std::vector<std::size_t> best_outranks;  // per placement: resamples in which the best outranked it
};

// Paired bootstrap: one draw of run indices for every placement.
BootstrapTally paired_bootstrap(const std::vector<const GroupPrediction*>& groups, std::size_t best,
                                const stats::BootstrapOptions& bootstrap) {
  const std::size_t runs = groups.front()->outcomes.size();
  std::vector<std::size_t> indices(runs);
  std::mt19937_64 engine(bootstrap.seed);
  BootstrapTally tally{std::vector<double>(groups.size(), 0.0), std::vector<std::size_t>(groups.size(), 0)};
  std::vector<Score> resampled(groups.size());
  for (std::size_t b = 0; b < bootstrap.resamples; ++b) {
    for (auto& i : indices) i = stats::resample_index(engine, runs);
    for (std::size_t g = 0; g < groups.size(); ++g) resampled[g] = balance_score(groups[g]->outcomes, indices);
    std::vector<std::size_t> first;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      bool outranked = false;
      for (std::size_t h = 0; h < groups.size() && !outranked; ++h) outranked = outranks(resampled[h], resampled[g]);
      if (!outranked) first.push_back(g);
      if (g != best && outranks(resampled[best], resampled[g])) ++tally.best_outranks[g];
    }
    for (const std::size_t g : first) tally.wins[g] += 1.0 / static_cast<double>(first.size());
  }
  return tally;
}

stats::Candidate candidate(const GroupPrediction& group, const Score& s, double probability_best) {
  stats::Candidate c;
  c.group = qualified_name(group.scenario.group);
  c.value = static_cast<double>(s.stayed_up) / static_cast<double>(s.runs);
  c.probability_best = probability_best;
  c.summary = summary(s);
  c.measures = {{"success_rate", c.value},
                {"runs", static_cast<double>(s.runs)},
                {"stayed_up", static_cast<double>(s.stayed_up)}};
  if (s.stayed_up > 0) c.measures.emplace_back("rms_tilt_up_deg", s.rms_tilt_up_deg);
  if (s.stayed_up < s.runs) c.measures.emplace_back("mean_time_to_fall_s", s.mean_time_to_fall);
  return c;
}

}  // namespace

std::vector<stats::Recommendation> recommend_balance(const BalancePrediction& prediction,
                                                     const stats::PlacementStats& stats,
                                                     const stats::BootstrapOptions& bootstrap) {
  std::vector<stats::Recommendation> out;
  const double alpha = 1.0 - stats.confidence;
  for (const auto& across : stats.across) {
    const std::vector<const GroupPrediction*> groups = compared_groups(prediction, across);
    std::vector<std::size_t> every_run(groups.front()->outcomes.size());
    for (std::size_t i = 0; i < every_run.size(); ++i) every_run[i] = i;
    std::vector<Score> scores;
    for (const GroupPrediction* g : groups) scores.push_back(balance_score(g->outcomes, every_run));
    std::vector<std::size_t> order(groups.size());
    for (std::size_t g = 0; g < order.size(); ++g) order[g] = g;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return outranks(scores[a], scores[b]); });
    const std::size_t best = order.front();
    const BootstrapTally tally = paired_bootstrap(groups, best, bootstrap);

    stats::Recommendation r;
    r.at = across.at;
    r.criterion = criterion_text(prediction);
    r.criterion_key = "balance";
    r.value_heading = "predicted balance";
    r.resamples = bootstrap.resamples;
    r.resampled = "the simulated runs, paired across placements";
    r.ranking_rule = "Ranked by the share of runs that stayed up for the whole run; between equal shares by the lower "
                     "RMS tilt of the runs that stayed up, or, when none did, by the longer mean time to fall.";
    const double resamples = static_cast<double>(std::max<std::size_t>(1, bootstrap.resamples));
    for (const std::size_t g : order) {
      r.candidates.push_back(candidate(*groups[g], scores[g], tally.wins[g] / resamples));
      if (g != best && static_cast<double>(tally.best_outranks[g]) < (1.0 - alpha / 2.0) * resamples)
        r.indistinguishable.push_back(qualified_name(groups[g]->scenario.group));
    }
    r.indistinguishable_rule = "a placement is indistinguishable when the best does not outrank it in at least " +
                               format_number(100.0 * (1.0 - alpha / 2.0)) + " % of the paired bootstrap resamples";
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace imutk::sim
