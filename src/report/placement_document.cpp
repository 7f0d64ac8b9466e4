#include <algorithm>
#include <cmath>

#include "imutk/report/format.hpp"
#include "imutk/report/placement_report.hpp"
#include "placement_figures.hpp"
#include "utc.hpp"

namespace imutk::report {
namespace {

std::string pct(double confidence) { return significant(confidence * 100.0, 3) + " %"; }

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

Section table_section(const stats::PlacementStats& stats) {
  Table table;
  table.caption = "Table 4.1 reproduced: per group, over its recordings (" + stats.units + ")";
  table.header = {"group", "recordings", "mean of stds", "published std", "mean of means", "published mean",
                  "pooled std", "chi\u00b2 " + pct(stats.confidence) + " CI", "bootstrap " + pct(stats.confidence) + " CI",
                  "std of recording means", "mismatch"};
  bool any_published = false;
  for (const auto& g : stats.groups) {
    any_published = any_published || g.published_std || g.published_mean;
    std::string mismatch;
    for (const auto& m : g.mismatches()) mismatch += (mismatch.empty() ? "" : ", ") + m;
    table.rows.push_back({{g.name, false, ""},
                          {std::to_string(g.recordings.size()), false, ""},
                          {fixed(g.mean_of_stds, 4), false, ""},
                          published_cell(g.published_std),
                          {fixed(g.mean_of_means, 4), false, ""},
                          published_cell(g.published_mean),
                          {fixed(g.pooled.value, 4), false, ""},
                          {range(g.pooled.ci, 4), false, ""},
                          {range(g.pooled_std_bootstrap, 4), false, ""},
                          {fixed(g.between_recording_std_of_mean, 3), false, ""},
                          {mismatch.empty() ? (g.published_std || g.published_mean ? "none" : "\u2014") : mismatch,
                           !mismatch.empty(), ""}});
  }
  table.note = std::string(any_published ? "A published figure is flagged when it differs from the recomputed one by "
                                           "more than half a unit in its last printed digit. "
                                         : "") +
               "The chi-squared interval counts every sample as independent and is far too narrow for these "
               "autocorrelated recordings; the bootstrap over recordings (the real replicates, seeded) is the honest one.";
  Section section{"table-4-1", "Table 4.1 reproduced", {}};
  section.blocks.emplace_back(Paragraph{
      "The thesis reports, per group, the mean over its recordings of each recording's standard deviation and of "
      "its mean. Both are recomputed here from the data, beside the pooled standard deviation and its intervals."});
  Bullets labels;
  for (const auto& g : stats.groups)
    if (!g.label.empty()) labels.items.push_back(g.name + ": " + g.label);
  if (!labels.items.empty()) section.blocks.emplace_back(std::move(labels));
  section.blocks.emplace_back(std::move(table));
  return section;
}

Section tests_section(const stats::PlacementStats& stats) {
  Section section{"tests", "Tests", {}};
  section.blocks.emplace_back(Paragraph{
      "Replicates are recordings, not samples: the samples within one recording are strongly autocorrelated (the "
      "motor disturbance is a slow oscillation), so each recording contributes one number, the log of its standard "
      "deviation. Differences of logs are ratios of standard deviations. Pairwise comparisons are Welch t tests, "
      "Holm-adjusted over all pairs of motor-enabled placements; significance at " +
      fixed((1.0 - stats.confidence) * 100.0, 0) + " %. With six recordings per group the p-values rest on about "
      "ten degrees of freedom per comparison, and on the assumption that the recordings are independent repeats."});
  const auto& across = stats.across_positions;
  if (!across.groups.empty()) {
    Table table;
    table.caption = "Do the noise levels differ across the motor-enabled placements?";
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
  }
  if (!stats.pairwise.empty()) {
    Table table;
    table.caption = "Pairwise comparisons of the recordings' stds";
    table.header = {"a", "b", "mean of stds a", "mean of stds b", "ratio a/b", pct(stats.confidence) + " CI",
                    "Welch p", "Holm p", "significant"};
    for (const auto& c : stats.pairwise)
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
  if (!stats.ranking.empty()) {
    Table table;
    table.caption = "Ranking of the motor-enabled placements, quietest first";
    table.header = {"rank", "group", "mean of stds", "pooled std", "significantly quieter than",
                    "not distinguishable from"};
    for (const auto& r : stats.ranking) {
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
  if (!stats.motor_effects.empty()) {
    Table table;
    table.caption = "Motor on versus off at the same placement";
    table.header = {"placement", "std off", "std on", "ratio on/off", pct(stats.confidence) + " CI", "Welch p",
                    "mean shift on\u2212off", "p"};
    for (const auto& m : stats.motor_effects)
      table.rows.push_back({{m.position, false, ""},
                            {fixed(m.std_effect.std_b, 3), false, ""},
                            {fixed(m.std_effect.std_a, 3), false, ""},
                            {fixed(m.std_effect.ratio, 2), false, ""},
                            {range(m.std_effect.ratio_ci, 2), false, ""},
                            {p_value(m.std_effect.welch.p), false, ""},
                            {fixed(m.mean_shift.difference, 3), false, ""},
                            {p_value(m.mean_shift.p), false, ""}});
    section.blocks.emplace_back(std::move(table));
  }
  return section;
}

Section recordings_section(const stats::PlacementStats& stats) {
  Table table;
  table.caption = "Every recording (" + stats.units + ", seconds)";
  table.header = {"group", "recording", "samples", "rate [Hz]", "duration [s]", "mean", "std", "RMS about mean",
                  "min", "max", "drift [/s]", "drift s.e."};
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
  if (!set.manifest.source.empty()) facts.items.push_back("Source: " + set.manifest.source);
  facts.items.push_back("Tool: " + provenance.tool_version);
  if (!provenance.command_line.empty()) facts.items.push_back("Command: " + provenance.command_line);
  facts.items.push_back("Generated: " + (provenance.generated_utc.empty() ? utc_now() : provenance.generated_utc));
  facts.items.push_back("Confidence level: " + pct(stats.confidence) +
                        "; bootstrap: percentile, resampling whole recordings, fixed seed");
  section.blocks.emplace_back(std::move(facts));
  Table files;
  files.caption = "Recordings read";
  files.header = {"entry", "group", "file", "variable / column", "layout / time column"};
  for (const auto& group : set.manifest.groups)
    for (const auto& r : group.recordings) {
      std::string layout;
      if (r.is_mat) {
        layout = r.layout == io::MatLayout::rows ? "rows:" : r.layout == io::MatLayout::cols ? "cols:" : "detect:";
        for (std::size_t i = 0; i < r.layout_names.size(); ++i) layout += (i ? "," : "") + r.layout_names[i];
      } else {
        layout = r.time_column.empty() ? "(found by name)" : r.time_column;
      }
      files.rows.push_back({{r.where, false, ""},
                            {display_name({group.position, group.motor, group.label}), false, ""},
                            {r.file, false, ""},
                            {r.is_mat ? r.variable : r.value_column, false, ""},
                            {layout, false, ""}});
    }
  section.blocks.emplace_back(std::move(files));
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
                            const Provenance& provenance) {
  Document document;
  document.title = "Placement comparison: " + stats.name;
  std::size_t recordings = 0;
  for (const auto& g : stats.groups) recordings += g.recordings.size();
  document.subtitle = std::to_string(stats.groups.size()) + " groups, " + std::to_string(recordings) +
                      " recordings of " + stats.signal_name + (stats.units.empty() ? "" : " [" + stats.units + "]");
  document.sections.push_back({"summary", "Findings", {Bullets{placement_findings(stats)}}});
  document.sections.push_back(table_section(stats));
  document.sections.push_back(
      {"time-series",
       "Time series",
       {FigureBlock{"time_series",
                    "The first recording of each group over time, all on the same vertical scale (as the thesis's "
                    "Figure 4.2)" + stride_note(set) + ".",
                    time_series_figure(set, stats)}}});
  document.sections.push_back(
      {"spread",
       "Standard deviation per group",
       {FigureBlock{"std_per_group",
                    "Each recording's standard deviation (left), the group's pooled standard deviation with its " +
                        pct(stats.confidence) + " bootstrap interval over recordings (middle) and the published "
                        "figure where there is one (right).",
                    spread_figure(stats)}}});
  document.sections.push_back(
      {"allan",
       "Allan deviation",
       {FigureBlock{"oadev_per_group",
                    "Overlapping Allan deviation of the signal per group (octave averaging factors; the recordings' "
                    "Allan variances averaged). A slope of -1/2 is white noise, a rising curve slow wander or drift, "
                    "a bump a periodic disturbance.",
                    allan_figure(stats)}}});
  document.sections.push_back(tests_section(stats));
  document.sections.push_back(recordings_section(stats));
  document.sections.push_back(provenance_section(set, stats, provenance));
  document.results = placement_results(set, stats, provenance);
  return document;
}

}  // namespace imutk::report
