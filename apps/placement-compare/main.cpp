// placement-compare: per-placement statistics and a report (HTML, Markdown, JSON) from a placement manifest.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/number_format.hpp"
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

// --simulate and its options; the defaults are balance-sim's. No plant or gyro noise is assumed: they come from the
// command line or the manifest (report::simulation_source).
struct SimulateOptions {
  bool enabled = false, map = false;
  std::string plant, gyro_noise, positions, map_grid = "20x20", map_reference;
  std::string controller = imutk::sim::to_string(imutk::sim::ControllerChoice{}.kind);
  std::string rate = imutk::format_number(imutk::sim::ControllerChoice{}.rate_hz);
  double duration = imutk::sim::MonteCarloOptions{}.duration, map_duration = 0.0;
  int runs = imutk::sim::MonteCarloOptions{}.runs, delay = imutk::sim::ControllerChoice{}.delay_samples, map_runs = 0;

  [[nodiscard]] imutk::report::PlacementSimulation setup(double confidence, const imutk::stats::Manifest& manifest) const {
    imutk::report::PlacementSimulation simulation;
    simulation.controllers = imutk::report::controller_choices(controller, rate, delay);
    simulation.monte_carlo.runs = runs;
    simulation.monte_carlo.duration = duration;
    simulation.monte_carlo.confidence = confidence;
    imutk::report::SimulationSource source = imutk::report::simulation_source(manifest, plant, gyro_noise);
    simulation.plant_file = source.plant;
    simulation.gyro = source.gyro;
    if (!positions.empty()) simulation.positions = imutk::sim::load_positions(positions);
    if (!map) return simulation;
    imutk::sim::PlacementMapOptions m;
    char x = 0, rest = 0;
    std::istringstream grid(map_grid);
    if (!(grid >> m.columns >> x >> m.rows) || x != 'x' || grid >> rest)
      throw imutk::UsageError("--map-grid: expected COLUMNSxROWS, e.g. 20x20, not " + map_grid);
    m.monte_carlo = simulation.monte_carlo;
    if (map_runs > 0) m.monte_carlo.runs = map_runs;
    if (map_duration > 0.0) m.monte_carlo.duration = map_duration;
    m.reference = map_reference;
    simulation.map = m;
    return simulation;
  }
};

// Every flag; the --simulate ones in SimulateOptions.
struct Options {
  std::string manifest_path, out_dir, formats = "html,md,json", criterion_text = "std";
  double confidence = 0.95;
  bool quiet = false, demo = false, allow_outside_paths = false;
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
  app.add_flag("--allow-outside-paths", o.allow_outside_paths,
               "read recordings the manifest names outside its folder (refused by default)");
  app.add_flag("--simulate", o.simulate.enabled, "add a 'Predicted balance performance' section (balance simulation)");
  app.add_option("--sim-plant", o.simulate.plant,
                 "the robot for --simulate: a plant file (default: the manifest's \"plant\"; data/plants/thesis-text.json "
                 "is the thesis cube)");
  app.add_option("--sim-gyro-noise", o.simulate.gyro_noise,
                 "the study's gyro for --simulate: FIT.json[:CHANNEL] (allan-variance --fit) or N=..,B=..,K=.. in deg/s "
                 "units (default: the manifest's \"gyro_noise\")");
  app.add_option("--sim-controller", o.simulate.controller,
                 imutk::sim::controller_names_text() + ", or a list (thesis,lqr), for --simulate")
      ->capture_default_str();
  app.add_option("--sim-rate", o.simulate.rate, "control rate for --simulate, Hz (one, or one per controller)")
      ->capture_default_str();
  app.add_option("--positions", o.simulate.positions,
                 "placement positions for a manifest without them (data/thesis/positions.json for the thesis cube)");
  app.add_flag("--map", o.simulate.map, "with --simulate: map the balance over the cross-section and find the optimum");
  app.add_option("--map-grid", o.simulate.map_grid, "grid of --map, COLUMNSxROWS")->capture_default_str();
  app.add_option("--map-runs", o.simulate.map_runs, "runs per grid point (default: --sim-runs)")->check(CLI::PositiveNumber);
  app.add_option("--map-duration", o.simulate.map_duration, "seconds per run on the map (default: --sim-duration)")
      ->check(CLI::PositiveNumber);
  app.add_option("--map-reference", o.simulate.map_reference,
                 "measured placement to state the optimum's gain against (default: the quietest)");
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
    if (o.simulate.enabled) imutk::cli::require_finite({{"--sim-duration", o.simulate.duration}});
    if (o.simulate.map && !o.simulate.enabled) throw imutk::UsageError("--map needs --simulate");
    const imutk::ProgressCallback progress = imutk::cli::progress_bar(o.quiet);
    if (o.demo && o.simulate.enabled)  // the generated manifest names no robot: checked before anything is written
      (void)imutk::sim::load_plant(o.simulate.setup(o.confidence, imutk::stats::Manifest{}).plant_file);
    if (o.demo) {
      if (o.out_dir.empty()) o.out_dir = "reports/demo";
      imutk::cli::require_report_folder(o.out_dir);
      o.manifest_path = imutk::stats::write_demo_set(std::filesystem::path(o.out_dir) / "data", {}, progress).string();
    }
    const imutk::stats::Criterion criterion = imutk::stats::parse_criterion(o.criterion_text);
    if (criterion.kind == imutk::stats::CriterionKind::balance && !o.simulate.enabled)
      throw imutk::UsageError("--criterion balance ranks the placements by the balance simulation: add --simulate");
    imutk::stats::Manifest manifest = imutk::stats::read_manifest(o.manifest_path, o.allow_outside_paths);
    imutk::stats::exclude_recordings(manifest, o.excluded);
    std::optional<imutk::report::PlacementSimulation> simulation;  // --simulate's inputs are checked before any work
    std::optional<imutk::sim::Plant> plant;
    if (o.simulate.enabled) {
      imutk::report::require_angle_in_degrees(manifest.signal_units);
      simulation = o.simulate.setup(o.confidence, manifest);
      plant.emplace(imutk::sim::load_plant(simulation->plant_file));
    }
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
    std::optional<imutk::report::PlacementPrediction> prediction;
    if (plant) prediction = imutk::report::simulate_placements(stats, *plant, *simulation, progress);
    const auto recommendations = criterion.kind == imutk::stats::CriterionKind::balance
                                     ? imutk::sim::recommend_balance(prediction->predictions.front(), stats,
                                                                     options.bootstrap)
                                     : imutk::stats::recommend(stats, criterion, options.bootstrap);
    imutk::report::Document document =
        imutk::report::placement_document(set, stats, recommendations, provenance, options.quality);
    if (prediction) imutk::report::add_prediction_section(document, stats, *prediction, *simulation);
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
