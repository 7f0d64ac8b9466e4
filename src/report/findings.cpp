#include <algorithm>
#include <cmath>
#include <utility>

#include "imutk/report/format.hpp"
#include "imutk/report/placement_report.hpp"
#include "text.hpp"

namespace imutk::report {
namespace {

std::string percent(double confidence) { return significant(confidence * 100.0, 3) + " %"; }

std::string with_units(double value, const std::string& units) {
  return significant(value, 3) + (units.empty() ? "" : " " + units);
}

std::string anova_sentence(const stats::AcrossPlacements& across, double alpha) {
  const auto& f = across.log_std_anova;
  const bool differ = f.p < alpha;
  return cat(differ ? "The noise level differs between the placements" : "No difference in noise level "
                                                                         "between the placements",
             at_conditions(across.at), differ ? " " : " is detectable ", "(", listing(across.groups),
             "; one-way ANOVA on the log of each recording's std, recordings as replicates: F(", fixed(f.df1, 0), ", ",
             fixed(f.df2, 0), ") = ", significant(f.statistic, 3), ", ", p_phrase(f.p), ").");
}

std::string quietest_sentence(const stats::AcrossPlacements& across, double alpha, const std::string& units) {
  const auto& best = across.ranking.front();
  std::string sentence = cat(best.group, " is the quietest placement", at_conditions(across.at),
                             " (mean of the recordings' stds ", with_units(best.mean_of_stds, units), ")");
  if (best.not_distinguishable_from.empty())
    sentence += ", significantly quieter than every other placement there.";
  else
    sentence += cat("; it is not distinguishable at ", fixed(alpha * 100.0, 0), " % from ",
                    listing(best.not_distinguishable_from), ".");
  return sentence;
}

// Written quieter first, whichever of the two the comparison calls a.
std::string pairwise_sentence(const stats::StdComparison& c, double confidence, const std::string& units) {
  const bool a_quieter = c.std_a < c.std_b;
  const std::string& quiet = a_quieter ? c.a : c.b;
  const std::string& loud = a_quieter ? c.b : c.a;
  const double ratio = a_quieter ? c.ratio : 1.0 / c.ratio;
  const double lo = a_quieter ? c.ratio_ci.lo : 1.0 / c.ratio_ci.hi;
  const double hi = a_quieter ? c.ratio_ci.hi : 1.0 / c.ratio_ci.lo;
  const std::string numbers =
      cat("(", with_units(std::min(c.std_a, c.std_b), units), " vs ", with_units(std::max(c.std_a, c.std_b), units),
          ", std ratio ", fixed(ratio, 2), ", ", percent(confidence), " CI ", fixed(lo, 2), "\u2013", fixed(hi, 2),
          "; Holm-adjusted ", p_phrase(c.p_holm), ")");
  return c.significant ? cat(quiet, " is quieter than ", loud, " ", numbers, ".")
                       : cat(quiet, " and ", loud, " are not distinguishable ", numbers, ".");
}

std::string paired_sentence(const stats::PairedComparison& m, const stats::PlacementStats& stats) {
  const auto& c = m.std_effect;
  const std::string& u = stats.units;
  const std::string change = !c.significant ? "does not detectably change" : c.ratio > 1.0 ? "raises" : "lowers";
  return cat("At ", m.placement, m.others.empty() ? "" : " (" + conditions_text(m.others) + ")", ", ", m.factor, " ",
             m.level_a, " instead of ", m.level_b, " ", change, " the std (", with_units(c.std_b, u), " at ",
             m.level_b, ", ", with_units(c.std_a, u), " at ", m.level_a, ", ratio ", fixed(c.ratio, 2), ", ",
             percent(stats.confidence), " CI ", fixed(c.ratio_ci.lo, 2), "\u2013", fixed(c.ratio_ci.hi, 2),
             ", Welch ", p_phrase(c.welch.p),
             c.p_holm != c.welch.p ? ", Holm-adjusted " + p_phrase(c.p_holm) : std::string(), "); the mean ",
             stats.signal_name, " shifts by ", with_units(m.mean_shift.difference, u), " (", p_phrase(m.mean_shift.p),
             ").");
}

std::string pseudo_replicated_contrast(const stats::AcrossPlacements& across) {
  const auto& bf = across.sample_level_brown_forsythe;
  return cat("For contrast, a Brown\u2013Forsythe test", at_conditions(across.at),
             " that counts every sample as independent gives F(", fixed(bf.df1, 0), ", ", fixed(bf.df2, 0), ") = ",
             significant(bf.statistic, 3), ", ", p_phrase(bf.p),
             "; the samples within a recording are autocorrelated, so that p-value overstates the evidence "
             "and is not used.");
}

// Empty when no recording has a quality flag.
std::string data_quality_sentence(const std::vector<stats::GroupStats>& groups) {
  std::size_t flagged = 0;
  std::vector<std::string> where;
  for (const auto& group : groups)
    for (const auto& flag : group.quality) {
      ++flagged;
      if (std::find(where.begin(), where.end(), flag.source) == where.end()) where.push_back(flag.source);
    }
  if (flagged == 0) return {};
  return cat("Data quality: ", count_of(flagged, "flag", "flags"), " on ",
             count_of(where.size(), "recording", "recordings"), " (", listing(where),
             "); see Data quality for the sample indices. Flagged recordings are still analysed unless the "
             "manifest or --exclude leaves them out.");
}

std::string unsupported_published(const std::string& group, const std::string& figure,
                                  const stats::PublishedCheck& check) {
  return "The published " + figure + " of " + group + " (" + fixed(check.published, check.decimals) +
         ") is not supported by the data: it gives " + fixed(check.recomputed, check.decimals + 2) + ", " +
         fixed(std::abs(check.difference), 3) + " away, more than the " + fixed(check.tolerance, check.decimals + 1) +
         " the printed digits allow.";
}

}  // namespace

std::vector<std::string> placement_findings(const stats::PlacementStats& stats) {
  std::vector<std::string> out;
  const double alpha = 1.0 - stats.confidence;
  for (const auto& across : stats.across) {
    out.push_back(anova_sentence(across, alpha));
    if (!across.ranking.empty()) out.push_back(quietest_sentence(across, alpha, stats.units));
    for (const auto& c : across.pairwise) out.push_back(pairwise_sentence(c, stats.confidence, stats.units));
  }
  for (const auto& m : stats.paired) out.push_back(paired_sentence(m, stats));
  for (const auto& across : stats.across) out.push_back(pseudo_replicated_contrast(across));
  if (auto quality = data_quality_sentence(stats.groups); !quality.empty()) out.push_back(std::move(quality));
  for (const auto& group : stats.groups) {
    if (group.published_std && !group.published_std->supported)
      out.push_back(unsupported_published(group.name, "mean of stds", *group.published_std));
    if (group.published_mean && !group.published_mean->supported)
      out.push_back(unsupported_published(group.name, "mean of means", *group.published_mean));
  }
  return out;
}

}  // namespace imutk::report
