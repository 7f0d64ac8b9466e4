// placement-compare: per-placement statistics and a report (HTML, Markdown, JSON) from a placement manifest.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "cli.hpp"
#include "imutk/core/error.hpp"
#include "imutk/report/document.hpp"
#include "imutk/report/format.hpp"
#include "imutk/report/placement_report.hpp"
#include "imutk/report/prediction_section.hpp"
#include "imutk/report/writer.hpp"
#include "imutk/stats/demo_set.hpp"
#include "imutk/stats/manifest.hpp"
#include "imutk/stats/placement.hpp"
#include "imutk/stats/recommendation.hpp"
#include "imutk/sim/balance_recommendation.hpp"
#include "imutk/sim/controller_choice.hpp"
#include "imutk/sim/monte_carlo.hpp"
#include "imutk/sim/plant.hpp"
#include "imutk/sim/plant_parameters.hpp"

namespace {

std::string quoted_command_line(int argc, char** argv) {
  std::string out;
  for (int i = 0; i < argc; ++i) {
    std::string arg = argv[i];
    if (i == 0) arg = std::filesystem::path(arg).filename().string();
    const bool plain = arg.find_first_of(" \t\"'$\\") == std::string::npos && !arg.empty();
    out += (i ? " " : "") + (plain ? arg : "'" + arg + "'");
  }
  return out;
}

// --simulate and its options; the defaults are balance-sim's.
struct SimulateOptions {
  bool enabled = false;
  std::string plant = IMUTK_DATA_DIR "/plants/thesis-text.json";  // the shipped plant, wherever the command runs
  std::string controller = imutk::sim::to_string(imutk::sim::ControllerChoice{}.kind);
  double rate = imutk::sim::ControllerChoice{}.rate_hz, duration = imutk::sim::MonteCarloOptions{}.duration;
  int runs = imutk::sim::MonteCarloOptions{}.runs, delay = imutk::sim::ControllerChoice{}.delay_samples;

  [[nodiscard]] imutk::report::PlacementSimulation setup(double confidence) const {
    imutk::report::PlacementSimulation simulation;
    simulation.controller.kind = imutk::sim::controller_kind(controller);
    simulation.controller.rate_hz = rate;
    simulation.controller.delay_samples = delay;
    simulation.monte_carlo.runs = runs;
    simulation.monte_carlo.duration = duration;
    simulation.monte_carlo.confidence = confidence;
    return simulation;
  }
};

// Every flag; the --simulate ones in SimulateOptions.
struct Options {
  std::string manifest_path, out_dir, formats = "html,md,json", criterion_text = "std";
  double confidence = 0.95;
  bool quiet = false, demo = false;
  SimulateOptions simulate;
  std::vector<std::string> excluded;
};

void add_options(CLI::App& app, Options& o) {
  app.add_option("manifest", o.manifest_path, "placement manifest (JSON)");
  app.add_option("-o,--output", o.out_dir, "output folder (default reports/<manifest name slug>/, or reports/demo/)");
  app.add_option("--confidence", o.confidence, "confidence level of intervals; tests use alpha = 1 - confidence")
      ->check(imutk::cli::confidence_level());
  app.add_option("--format", o.formats, "comma-separated subset of html,md,json");
  app.add_flag("--demo", o.demo,
               "generate a synthetic placement data set (6 groups x 6 recordings, shaped like the founding study's) under "
               "OUTDIR/data and report on it");
  app.add_flag("-q,--quiet", o.quiet, "no progress bar, no summary");
  app.add_flag("--simulate", o.simulate.enabled, "add a 'Predicted balance performance' section (balance simulation)");
  app.add_option("--sim-plant", o.simulate.plant, "plant for --simulate")->capture_default_str();
  app.add_option("--sim-controller", o.simulate.controller, imutk::sim::controller_names_text() + " for --simulate")
      ->check(CLI::IsMember(imutk::sim::controller_names()))->capture_default_str();
  app.add_option("--sim-rate", o.simulate.rate, "control rate for --simulate, Hz")->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--sim-runs", o.simulate.runs, "runs per placement for --simulate")->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--sim-duration", o.simulate.duration, "seconds per run for --simulate")->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--sim-delay", o.simulate.delay, "computation delay for --simulate, samples")->check(CLI::Range(0, 10))
      ->capture_default_str();
  app.add_option("--criterion", o.criterion_text,
                 "what the recommendation ranks by: std (mean of the recordings' stds) or adev:TAU (Allan deviation "
                 "at TAU seconds) or balance (the predicted balance performance; needs --simulate)")
      ->capture_default_str();
  app.add_option("--exclude", o.excluded,
                 "leave a recording out: its entry (groups[1].recordings[0]) or source (file:variable, file:column), "
                 "optionally =reason; repeatable");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Compare IMU placements: per-recording and per-group statistics, tests across placements, and a "
               "report (report.html, report.md with figures, results.json).",
               "placement-compare"};
  Options o;
  add_options(app, o);
  imutk::cli::add_version(app);

  return imutk::cli::run(app, argc, argv, [&] {
    if (o.demo == !o.manifest_path.empty())
      throw imutk::UsageError(o.demo ? "give either a MANIFEST or --demo, not both"
                                     : "a MANIFEST (or --demo) is required");
    const imutk::report::OutputFormats output = imutk::report::parse_formats(o.formats);
    std::optional<imutk::sim::Plant> plant;  // --simulate's inputs are checked before any work
    if (o.simulate.enabled) {
      imutk::cli::require_finite({{"--sim-rate", o.simulate.rate}, {"--sim-duration", o.simulate.duration}});
      if (!std::filesystem::is_regular_file(o.simulate.plant))
        throw imutk::UsageError("--sim-plant: no plant file " + o.simulate.plant);
      plant.emplace(imutk::sim::load_plant(o.simulate.plant));
    }
    const imutk::ProgressCallback progress = imutk::cli::progress_bar(o.quiet);
    if (o.demo) {
      if (o.out_dir.empty()) o.out_dir = "reports/demo";
      imutk::cli::require_report_folder(o.out_dir);
      o.manifest_path = imutk::stats::write_demo_set(std::filesystem::path(o.out_dir) / "data", {}, progress).string();
    }
    const imutk::stats::Criterion criterion = imutk::stats::parse_criterion(o.criterion_text);
    if (criterion.kind == imutk::stats::CriterionKind::balance && !o.simulate.enabled)
      throw imutk::UsageError("--criterion balance ranks the placements by the balance simulation: add --simulate");
    imutk::stats::Manifest manifest = imutk::stats::read_manifest(o.manifest_path);
    imutk::stats::exclude_recordings(manifest, o.excluded);
    if (o.simulate.enabled) imutk::report::require_angle_in_degrees(manifest.signal_units);
    if (!manifest.migration.empty())
      std::cerr << "placement-compare: " << o.manifest_path << ": " << manifest.migration << "\n";
    if (o.out_dir.empty()) o.out_dir = "reports/" + imutk::stats::slug(manifest.name);
    imutk::cli::require_report_folder(o.out_dir);
    const imutk::stats::PlacementSet set = imutk::stats::load_placement_set(manifest, progress);
    imutk::stats::PlacementStatsOptions options;
    options.confidence = o.confidence;
    const imutk::stats::PlacementStats stats = imutk::stats::analyse(set, options, progress);
    imutk::report::Provenance provenance;
    provenance.manifest = o.manifest_path;
    provenance.tool_version = "placement-compare " IMUTK_VERSION;
    provenance.command_line = quoted_command_line(argc, argv);
    std::optional<imutk::sim::BalancePrediction> prediction;
    if (plant) prediction = imutk::report::simulate_placements(stats, *plant, o.simulate.setup(o.confidence), progress);
    const auto recommendations = criterion.kind == imutk::stats::CriterionKind::balance
                                     ? imutk::sim::recommend_balance(*prediction, stats, options.bootstrap)
                                     : imutk::stats::recommend(stats, criterion, options.bootstrap);
    imutk::report::Document document =
        imutk::report::placement_document(set, stats, recommendations, provenance, options.quality);
    if (prediction) imutk::report::add_prediction_section(document, stats, *prediction);
    const imutk::report::WriteSummary written = imutk::report::write_report(document, o.out_dir, output, progress);
    if (o.quiet) return;
    using imutk::report::fixed;
    std::cout << "group                 recs  mean of stds  mean of means  pooled std  published (std/mean)\n";
    for (const auto& g : stats.groups) {
      std::string published;
      if (g.published_std) published += fixed(g.published_std->published, g.published_std->decimals) +
                                         (g.published_std->supported ? "" : " (not supported)");
      if (g.published_mean) published += " / " + fixed(g.published_mean->published, g.published_mean->decimals) +
                                          (g.published_mean->supported ? "" : " (not supported)");
      std::printf("%-22s %4zu  %12s  %13s  %10s  %s\n", g.name.c_str(), g.recordings.size(),
                  fixed(g.mean_of_stds, 4).c_str(), fixed(g.mean_of_means, 4).c_str(),
                  fixed(g.pooled.value, 4).c_str(), published.c_str());
    }
    std::cout << "\n";
    for (const auto& sentence : imutk::report::recommendation_sentences(recommendations, stats.units))
      std::cout << "- " << sentence << "\n";
    for (const auto& sentence : imutk::report::placement_findings(stats)) std::cout << "- " << sentence << "\n";
    std::cout << "\nwrote";
    for (const auto& file : written.files) std::cout << " " << file.string();
    std::cout << "\n";
  });
}
