#include <algorithm>
#include <cmath>
#include <cstdint>

#include "imutk/io/read_options_json.hpp"
#include "imutk/report/format.hpp"
#include "imutk/report/placement_report.hpp"
#include "imutk/stats/placement_results_file.hpp"
#include "placement_figures.hpp"
#include "text.hpp"
#include "utc.hpp"

namespace imutk::report {
namespace {

std::string range(const stats::Interval& i, int decimals) {
  return fixed(i.lo, decimals) + "\u2013" + fixed(i.hi, decimals);
}

Cell published_cell(const std::optional<stats::PublishedCheck>& check) {
  if (!check) return {"\u2014", false, ""};
  Cell cell{fixed(check->published, check->decimals), !check->supported, ""};
  if (!check->supported)
    cell.note = "data give " + fixed(check->recomputed, 4) + "; differs by " + fixed(std::abs(check->difference), 4) +
                ", more than " + significant(check->tolerance, 2);
  return cell;
}

std::string units_or_note(const std::string& units) { return units.empty() ? "units not given" : units; }

Section groups_section(const stats::PlacementStats& stats) {
  bool any_published = false;
  for (const auto& g : stats.groups) any_published = any_published || g.published_std || g.published_mean;
  Table table;
  table.caption = "Per group, over its recordings (" + units_or_note(stats.units) + ")";
  table.header = {"group", "recordings", "mean of stds"};
  if (any_published) table.header.push_back("published std");
  table.header.push_back("mean of means");
  if (any_published) table.header.push_back("published mean");
  const std::string level = confidence_percent(stats.confidence);
  for (const std::string& column : std::vector<std::string>{"pooled std", "chi\u00b2 " + level + " CI",
                                                            "bootstrap " + level + " CI", "std of recording means"})
    table.header.push_back(column);
  if (any_published) table.header.push_back("mismatch");
  for (const auto& g : stats.groups) {
    std::string mismatch;
    for (const auto& m : g.mismatches()) mismatch += (mismatch.empty() ? "" : ", ") + m;
    std::vector<Cell> row{{g.name, false, ""}, {std::to_string(g.recordings.size()), false, ""},
                          {fixed(g.mean_of_stds, 4), false, ""}};
    if (any_published) row.push_back(published_cell(g.published_std));
    row.push_back({fixed(g.mean_of_means, 4), false, ""});
    if (any_published) row.push_back(published_cell(g.published_mean));
    row.push_back({fixed(g.pooled.value, 4), false, ""});
    row.push_back({range(g.pooled.ci, 4), false, ""});
    row.push_back({range(g.pooled_std_bootstrap, 4), false, ""});
    row.push_back({fixed(g.between_recording_std_of_mean, 3), false, ""});
    if (any_published)
      row.push_back({mismatch.empty() ? (g.published_std || g.published_mean ? "none" : "\u2014") : mismatch,
                     !mismatch.empty(), ""});
    table.rows.push_back(std::move(row));
  }
  table.note = std::string(any_published ? "A published figure is flagged when it differs from the recomputed one by "
                                           "more than half a unit in its last printed digit. "
                                         : "") +
               "The chi-squared interval counts every sample as independent and is far too narrow for "
               "autocorrelated recordings; the bootstrap over recordings (the real replicates, seeded) is the honest one.";
  Section section{"groups", any_published ? "Per-group statistics and the published figures" : "Per-group statistics",
                  {}};
  section.blocks.emplace_back(Paragraph{
      std::string("Per group: the mean over its recordings of each recording's standard deviation and of its mean") +
      (any_published ? ", which the manifest's published figures report and are checked against" : "") +
      ", beside the pooled standard deviation and its intervals."});
  section.blocks.emplace_back(std::move(table));
  return section;
}

// What was studied, from the manifest: placements, conditions, recordings, and what is compared with what.
// One function: the section's paragraphs and tables in the order the report shows them.
Section design_section(const stats::PlacementSet& set, const stats::PlacementStats& stats) {
  const auto& m = set.manifest;
  std::vector<std::string> placements;
  for (const auto& g : set.groups)
    if (std::find(placements.begin(), placements.end(), g.placement) == placements.end()) placements.push_back(g.placement);
  std::size_t fewest = SIZE_MAX, most = 0, total = 0, excluded = 0;
  for (const auto& g : set.groups) {
    fewest = std::min(fewest, g.recordings.size());
    most = std::max(most, g.recordings.size());
    total += g.recordings.size();
    excluded += g.excluded.size();
  }
  std::string text = cat("The study compares ", count_of(placements.size(), "placement", "placements"), " (",
                         listing(placements), ") by the ", stats.signal_name, " signal (",
                         units_or_note(stats.units), "): ", count_of(set.groups.size(), "group", "groups"), ", ",
                         count_of(total, "recording", "recordings"), " analysed (",
                         fewest == most ? std::to_string(most) : std::to_string(fewest) + " to " + std::to_string(most),
                         " per group)");
  text += excluded ? cat(", ", count_of(excluded, "recording", "recordings"), " left out (see Data quality).") : ".";
  if (m.factors.empty()) {
    text += " The manifest names no conditions, so every group is one placement and all are compared together.";
  } else {
    std::vector<std::string> factors;
    for (const auto& f : m.factors) factors.push_back(f.name + " (" + listing(f.levels) + ")");
    text += cat(" Conditions: ", listing(factors), ".");
  }
  std::vector<std::string> main;
  for (const auto& a : stats.across)
    main.push_back(cat(listing(a.groups), a.at.empty() ? "" : " at " + conditions_text(a.at)));
  text += main.empty() ? " No set of conditions was measured at two placements, so there is no comparison across "
                         "placements."
                       : cat(" Compared across placements: ", listing(main), ".");
  if (!stats.paired.empty()) {
    std::vector<std::string> paired;
    for (const auto& p : stats.paired)
      paired.push_back(cat(p.factor, " ", p.level_a, " vs ", p.level_b, " at ", p.placement));
    text += cat(" Compared at the same placement: ", listing(paired), ".");
  }
  Section section{"design", "Study design", {Paragraph{text}}};
  bool any_position = false, any_description = false;
  for (const auto& g : set.groups) any_position = any_position || g.position_m, any_description |= !g.description.empty();
  Table table;
  table.caption = "Groups";
  table.header = {"group", "placement"};
  for (const auto& f : m.factors) table.header.push_back(f.name);
  if (any_position) table.header.push_back("position x, y, z [m]");
  if (any_description) table.header.push_back("description");
  table.header.push_back("recordings");
  for (const auto& g : set.groups) {
    std::vector<Cell> row{{g.name, false, ""}, {g.placement, false, ""}};
    for (const auto& c : g.conditions) row.push_back({c.level, false, ""});
    if (any_position)
      row.push_back({g.position_m ? cat(significant((*g.position_m)[0], 3), ", ", significant((*g.position_m)[1], 3),
                                        ", ", significant((*g.position_m)[2], 3))
                                  : "\u2014",
                     false, ""});
    if (any_description) row.push_back({g.description.empty() ? "\u2014" : g.description, false, ""});
    row.push_back({std::to_string(g.recordings.size()), false, ""});
    table.rows.push_back(std::move(row));
  }
  section.blocks.emplace_back(std::move(table));
  return section;
}

void pairwise_and_ranking(Section& section, const stats::AcrossPlacements& across, double confidence);
void paired_table(Section& section, const stats::PlacementStats& stats);

// How many replicates the tests rest on: a Welch test of two groups of n has about 2 (n - 1) degrees of freedom.
std::string replicate_note(const stats::PlacementStats& stats) {
  std::size_t fewest = SIZE_MAX, most = 0;
  for (const auto& g : stats.groups) fewest = std::min(fewest, g.recordings.size()), most = std::max(most, g.recordings.size());
  if (stats.groups.empty()) return "";
  const std::string per_group = fewest == most ? std::to_string(most) : std::to_string(fewest) + " to " + std::to_string(most);
  const std::string dof = fewest == most ? std::to_string(2 * (most - 1))
                                         : std::to_string(2 * (fewest - 1)) + " to " + std::to_string(2 * (most - 1));
  return cat("With ", per_group, " recordings per group the p-values rest on at most about ", dof,
             " degrees of freedom per comparison.");
}

Section tests_section(const stats::PlacementStats& stats) {
  Section section{"tests", "Tests", {}};
  section.blocks.emplace_back(Paragraph{
      "Replicates are recordings, not samples: the samples within one recording are autocorrelated, so each "
      "recording contributes one number, the log of its standard deviation. Differences of logs are ratios of "
      "standard deviations. Pairwise comparisons are Welch t tests, Holm-adjusted over all pairs of placements "
      "compared together; significance at " +
      fixed((1.0 - stats.confidence) * 100.0, 0) + " %. " + replicate_note(stats) +
      " The tests assume that the recordings are independent repeats."});
  for (const auto& across : stats.across) {
    const std::string at = at_conditions(across.at);
    Table table;
    table.caption = "Do the noise levels differ across the placements" + at + "?";
    table.header = {"test", "observations", "F", "df", "p"};
    const auto row = [&](const std::string& test, const std::string& observations, const stats::FTest& f) {
      table.rows.push_back({{test, false, ""},
                            {observations, false, ""},
                            {significant(f.statistic, 4), false, ""},
                            {fixed(f.df1, 0) + ", " + fixed(f.df2, 0), false, ""},
                            {p_value(f.p), false, ""}});
    };
    row("one-way ANOVA (primary)", "log std of each recording", across.log_std_anova);
    row("Brown\u2013Forsythe (assumption check)", "log std of each recording: do they scatter alike in every group?",
        across.brown_forsythe_on_log_stds);
    row("Brown\u2013Forsythe, sample level", "every sample minus its recording mean (pseudo-replicated, not used)",
        across.sample_level_brown_forsythe);
    section.blocks.emplace_back(std::move(table));
    pairwise_and_ranking(section, across, stats.confidence);
  }
  paired_table(section, stats);
  return section;
}

void pairwise_and_ranking(Section& section, const stats::AcrossPlacements& across, double confidence) {
  const std::string at = at_conditions(across.at);
  {
    Table table;
    table.caption = "Pairwise comparisons of the recordings' stds" + at;
    table.header = {"a", "b", "mean of stds a", "mean of stds b", "ratio a/b", confidence_percent(confidence) + " CI",
                    "Welch p", "Holm p", "significant"};
    for (const auto& c : across.pairwise)
      table.rows.push_back({{c.a, false, ""},
                            {c.b, false, ""},
                            {fixed(c.std_a, 3), false, ""},
                            {fixed(c.std_b, 3), false, ""},
                            {fixed(c.ratio, 3), false, ""},
                            {range(c.ratio_ci, 3), false, ""},
                            {p_value(c.welch.p), false, ""},
                            {p_value(c.p_holm), false, ""},
                            {c.significant ? "yes" : "no", false, ""}});
    section.blocks.emplace_back(std::move(table));
  }
  {
    Table table;
    table.caption = "Ranking of the placements" + at + ", quietest first";
    table.header = {"rank", "group", "mean of stds", "pooled std", "significantly quieter than",
                    "not distinguishable from"};
    for (const auto& r : across.ranking) {
      std::string beats, ties;
      for (const auto& name : r.significantly_quieter_than) beats += (beats.empty() ? "" : ", ") + name;
      for (const auto& name : r.not_distinguishable_from) ties += (ties.empty() ? "" : ", ") + name;
      table.rows.push_back({{std::to_string(r.rank), false, ""},
                            {r.group, false, ""},
                            {fixed(r.mean_of_stds, 3), false, ""},
                            {fixed(r.pooled_std, 3), false, ""},
                            {beats.empty() ? "\u2014" : beats, false, ""},
                            {ties.empty() ? "\u2014" : ties, false, ""}});
    }
    section.blocks.emplace_back(std::move(table));
  }
}

void paired_table(Section& section, const stats::PlacementStats& stats) {
  if (stats.paired.empty()) return;
  Table table;
  table.caption = "One condition changed at the same placement";
  table.header = {"placement", "condition", "other conditions", "level a", "level b", "std a", "std b", "ratio a/b",
                  confidence_percent(stats.confidence) + " CI", "Welch p", "Holm p", "mean shift a\u2212b", "p"};
  for (const auto& m : stats.paired)
    table.rows.push_back({{m.placement, false, ""},
                          {m.factor, false, ""},
                          {m.others.empty() ? "\u2014" : conditions_text(m.others), false, ""},
                          {m.level_a, false, ""},
                          {m.level_b, false, ""},
                          {fixed(m.std_effect.std_a, 3), false, ""},
                          {fixed(m.std_effect.std_b, 3), false, ""},
                          {fixed(m.std_effect.ratio, 2), false, ""},
                          {range(m.std_effect.ratio_ci, 2), false, ""},
                          {p_value(m.std_effect.welch.p), false, ""},
                          {p_value(m.std_effect.p_holm), false, ""},
                          {fixed(m.mean_shift.difference, 3), false, ""},
                          {p_value(m.mean_shift.p), false, ""}});
  table.note = "Holm-adjusted over the level pairs compared at the same placement (equal to the Welch p for two levels).";
  section.blocks.emplace_back(std::move(table));
}

Section recordings_section(const stats::PlacementStats& stats) {
  Table table;
  const std::string u = units_or_note(stats.units);
  table.caption = "Every analysed recording (" + u + "; time in seconds)";
  table.header = {"group", "recording", "samples", "rate [Hz]", "duration [s]", "mean", "std", "RMS about mean",
                  "min", "max", stats.units.empty() ? "drift [per s]" : "drift [" + stats.units + "/s]", "drift s.e."};
  for (const auto& g : stats.groups)
    for (const auto& r : g.recordings)
      table.rows.push_back({{g.name, false, ""},
                            {r.source, false, ""},
                            {std::to_string(r.samples), false, ""},
                            {fixed(r.rate_hz, 2), false, ""},
                            {fixed(r.duration_s, 3), false, ""},
                            {fixed(r.mean, 4), false, ""},
                            {fixed(r.std, 4), false, ""},
                            {fixed(r.rms_about_mean, 4), false, ""},
                            {fixed(r.min, 3), false, ""},
                            {fixed(r.max, 3), false, ""},
                            {significant(r.drift_slope, 3), false, ""},
                            {significant(r.drift_slope_stderr, 2), false, ""}});
  table.note = "The drift's standard error assumes independent residuals; with autocorrelated noise it is too small.";
  Section section{"recordings", "Recordings", {}};
  section.blocks.emplace_back(std::move(table));
  return section;
}

Section provenance_section(const stats::PlacementSet& set, const stats::PlacementStats& stats,
                           const Provenance& provenance) {
  Section section{"provenance", "Provenance", {}};
  Bullets facts;
  facts.items.push_back("Manifest: " + provenance.manifest);
  if (!set.manifest.migration.empty())
    facts.items.push_back("Manifest migrated on reading: " + set.manifest.migration +
                          " (the file is unchanged; write the new keys to silence this)");
  if (!set.manifest.source.empty()) facts.items.push_back("Source: " + set.manifest.source);
  facts.items.push_back("Tool: " + provenance.tool_version);
  if (!provenance.command_line.empty()) facts.items.push_back("Command: " + provenance.command_line);
  facts.items.push_back("Generated: " + (provenance.generated_utc.empty() ? utc_now() : provenance.generated_utc));
  facts.items.push_back("Confidence level: " + confidence_percent(stats.confidence) +
                        "; bootstrap: percentile, resampling whole recordings, fixed seed");
  section.blocks.emplace_back(std::move(facts));
  Table files;
  files.caption = "Recordings read";
  files.header = {"entry", "group", "file", "variable / column", "layout / time column", "excluded"};
  for (const auto& group : set.manifest.groups)
    for (const auto& r : group.recordings) {
      const std::string layout = io::names_channels(r.read)   ? io::layout_text(r.read)
                                 : r.read.time_column.empty() ? "(found by name)"
                                                              : r.read.time_column;
      files.rows.push_back({{r.where, false, ""},
                            {stats::group_name(set.manifest, group), false, ""},
                            {r.file, false, ""},
                            {r.variable_or_column(), false, ""},
                            {layout, false, ""},
                            {r.excluded.empty() ? "\u2014" : r.excluded, !r.excluded.empty(), ""}});
    }
  section.blocks.emplace_back(std::move(files));
  return section;
}

Section quality_section(const stats::PlacementSet& set, const stats::PlacementStats& stats,
                        const stats::QualityOptions& options) {
  Section section{"quality", "Data quality", {}};
  Table table;
  table.caption = "Flags per recording (sample indices from 0, in the recording as read)";
  table.header = {"group", "recording", "entry", "issue", "samples", "detail"};
  for (const auto& g : stats.groups)
    for (const auto& flag : g.quality) {
      std::string samples;
      for (const auto i : flag.samples) samples += (samples.empty() ? "" : ", ") + std::to_string(i);
      if (flag.count > flag.samples.size()) samples += cat(" \u2026 (", std::to_string(flag.count), " in all)");
      table.rows.push_back({{g.name, false, ""},
                            {flag.source, false, ""},
                            {flag.where, false, ""},
                            {stats::to_string(flag.kind), true, ""},
                            {samples.empty() ? "whole recording" : samples, false, ""},
                            {flag.detail, false, ""}});
    }
  const std::string rules = cat(
      "Checked: spikes (a first difference more than ", significant(options.spike_sigmas, 3),
      " robust standard deviations, from the median absolute deviation of the differences, away from the median "
      "difference), stuck values (a run of equal samples expected fewer than ",
      significant(options.stuck_expected_count, 2), " times given how often the recording repeats a value), "
      "saturation (repeated samples at the recording's extreme), clock gaps (a time step over ",
      significant(options.gap_factor, 3), " times the median, or not increasing) and outlier recordings (log std or "
      "mean outside the other recordings' t prediction interval, Bonferroni at ",
      significant(100.0 * options.outlier_alpha, 2), " %; needs three recordings).");
  section.blocks.emplace_back(Paragraph{table.rows.empty() ? "No recording was flagged. " + rules : rules});
  if (!table.rows.empty()) {
    table.note = "Flagged recordings are analysed as they are. To leave one out, add \"exclude\": \"reason\" to its "
                 "manifest entry or run with --exclude ENTRY=reason.";
    section.blocks.emplace_back(std::move(table));
  }
  Table excluded;
  excluded.caption = "Recordings left out";
  excluded.header = {"group", "entry", "recording", "reason"};
  for (const auto& g : set.groups)
    for (const auto& r : g.excluded)
      excluded.rows.push_back({{g.name, false, ""}, {r.where, false, ""}, {r.source, false, ""}, {r.reason, false, ""}});
  if (!excluded.rows.empty()) section.blocks.emplace_back(std::move(excluded));
  return section;
}

std::string percent_text(double fraction) { return fixed(100.0 * fraction, fraction > 0.0 && fraction < 0.01 ? 2 : 1) + " %"; }

}  // namespace

std::vector<std::string> recommendation_sentences(const std::vector<stats::Recommendation>& recommendations,
                                                  const std::string& units) {
  std::vector<std::string> out;
  for (const auto& r : recommendations) {
    if (r.candidates.empty()) continue;
    const auto& best = r.candidates.front();
    const std::string value =
        best.summary.empty() ? " (" + significant(best.value, 3) + (units.empty() ? "" : " " + units) + ")"
                             : ": " + best.summary;
    std::string sentence =
        cat("Best placement", at_conditions(r.at), ": ", best.group, ", on the ", r.criterion, value,
            ". It comes out best in ", percent_text(best.probability_best), " of ", std::to_string(r.resamples),
            " bootstrap resamples of ", r.resampled);
    std::vector<std::string> runners;
    for (std::size_t i = 1; i < r.candidates.size() && i < 3; ++i)
      if (r.candidates[i].probability_best > 0.0)
        runners.push_back(r.candidates[i].group + " in " + percent_text(r.candidates[i].probability_best));
    sentence += runners.empty() ? "." : cat(" (", listing(runners), ").");
    sentence += r.indistinguishable.empty()
                    ? cat(" It can be told apart from every other placement (", r.indistinguishable_rule, ").")
                    : cat(" It cannot be told apart from ", listing(r.indistinguishable), " (",
                          r.indistinguishable_rule, ").");
    out.push_back(sentence);
  }
  return out;
}

namespace {

Section recommendation_section(const stats::PlacementStats& stats,
                               const std::vector<stats::Recommendation>& recommendations) {
  Section section{"recommendation", "Recommendation", {}};
  const auto sentences = recommendation_sentences(recommendations, stats.units);
  if (sentences.empty())
    section.blocks.emplace_back(Paragraph{"No recommendation: no set of conditions was measured at two or more "
                                          "placements."});
  else
    section.blocks.emplace_back(Bullets{sentences});
  for (const auto& r : recommendations) {
    Table table;
    table.caption = "Placements" + at_conditions(r.at) + " by the " + r.criterion + ", best first";
    table.header = {"group",
                    r.value_heading.empty() ? r.criterion + (stats.units.empty() ? "" : " [" + stats.units + "]")
                                            : r.value_heading,
                    "probability best (bootstrap)", "distinguishable from the best"};
    for (std::size_t i = 0; i < r.candidates.size(); ++i) {
      const auto& c = r.candidates[i];
      const bool tied = std::find(r.indistinguishable.begin(), r.indistinguishable.end(), c.group) !=
                        r.indistinguishable.end();
      table.rows.push_back({{c.group, false, ""},
                            {c.summary.empty() ? significant(c.value, 4) : c.summary, false, ""},
                            {percent_text(c.probability_best), false, ""},
                            {i == 0 ? "(best)" : tied ? "no" : "yes", false, ""}});
    }
    table.note = (r.ranking_rule.empty() ? "" : r.ranking_rule + " ") + "The probability comes from resampling " + r.resampled + "; with few of them it can be near 100 % "
                 "for a placement the test cannot separate from the next. Whether two placements can be told apart "
                 "is the test's call (" + r.indistinguishable_rule + ").";
    section.blocks.emplace_back(std::move(table));
  }
  return section;
}

std::string stride_note(const stats::PlacementSet& set) {
  std::size_t stride = 1;
  for (const auto& g : set.groups) stride = std::max(stride, time_series_stride(g.recordings.front().values.size()));
  return stride == 1 ? "" : "; every " + std::to_string(stride) + (stride == 2 ? "nd" : stride == 3 ? "rd" : "th") +
                                " sample drawn";
}

}  // namespace

Document placement_document(const stats::PlacementSet& set, const stats::PlacementStats& stats,
                            const std::vector<stats::Recommendation>& recommendations, const Provenance& provenance,
                            const stats::QualityOptions& quality) {
  Document document;
  document.title = "Placement comparison: " + stats.name;
  std::size_t recordings = 0;
  for (const auto& g : stats.groups) recordings += g.recordings.size();
  document.subtitle = count_of(stats.groups.size(), "group", "groups") + ", " +
                      count_of(recordings, "recording", "recordings") + " of " + stats.signal_name + " [" +
                      units_or_note(stats.units) + "]";
  bool any_published = false;
  for (const auto& g : stats.groups) any_published = any_published || g.published_std;
  document.sections.push_back(recommendation_section(stats, recommendations));
  document.sections.push_back(design_section(set, stats));
  document.sections.push_back({"summary", "Findings", {Bullets{placement_findings(stats)}}});
  document.sections.push_back(groups_section(stats));
  document.sections.push_back(quality_section(set, stats, quality));
  document.sections.push_back(
      {"time-series",
       "Time series",
       {FigureBlock{"time_series",
                    "The first analysed recording of each group over time, one panel per group, all on the same "
                    "vertical scale" + stride_note(set) + ".",
                    time_series_figure(set, stats)}}});
  document.sections.push_back(
      {"spread",
       "Standard deviation per group",
       {FigureBlock{"std_per_group",
                    "Per group (named on the axis): each recording's standard deviation (circles), the group's "
                    "pooled standard deviation with its " + confidence_percent(stats.confidence) +
                        " bootstrap interval over recordings (squares with bars)" +
                        (any_published ? " and the published figure where there is one (diamonds)." : "."),
                    spread_figure(stats)}}});
  document.sections.push_back(
      {"allan",
       "Allan deviation",
       {FigureBlock{"oadev_per_group",
                    "Overlapping Allan deviation of the signal per group (octave averaging factors; the recordings' "
                    "Allan variances averaged), with bars spanning the recordings' own 68 % bounds, one marker shape "
                    "per group. A slope of -1/2 is white noise, a rising curve slow wander or drift, a bump a "
                    "periodic disturbance.",
                    allan_figure(stats)}}});
  document.sections.push_back(tests_section(stats));
  document.sections.push_back(recordings_section(stats));
  document.sections.push_back(provenance_section(set, stats, provenance));
  stats::ResultsProvenance written{provenance.manifest,
                                   "",
                                   "",
                                   provenance.tool_version,
                                   provenance.command_line,
                                   provenance.generated_utc.empty() ? utc_now() : provenance.generated_utc,
                                   {}};
  document.results = stats::to_json(
      stats::placement_results_file(set, stats, recommendations, placement_findings(stats), std::move(written)));
  return document;
}

}  // namespace imutk::report
