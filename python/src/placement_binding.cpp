// imutk.placement_study: what `placement-compare MANIFEST [--simulate]` computes, as its results.json document
// (report/placement_report.hpp writes it), and with out_dir the same report files. The GIL is released throughout.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "json_value.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/number_format.hpp"
#include "imutk/report/document.hpp"
#include "imutk/report/placement_report.hpp"
#include "imutk/report/prediction_section.hpp"
#include "imutk/report/writer.hpp"
#include "imutk/sim/balance_recommendation.hpp"
#include "imutk/sim/controller.hpp"
#include "imutk/sim/plant.hpp"
#include "imutk/sim/plant_parameters.hpp"
#include "imutk/stats/manifest.hpp"
#include "imutk/stats/placement.hpp"
#include "imutk/stats/placement_set.hpp"
#include "imutk/stats/recommendation.hpp"

namespace py = pybind11;

namespace imutk::python {
namespace {

struct Simulation {
  bool enabled = false;
  std::string plant, gyro_noise, controller;
  double rate_hz = 0.0, duration_s = 0.0;
  int runs = 0, delay = 0;
  std::size_t threads = 0;
};

py::tuple placement_study(const std::string& manifest_path, double confidence, const std::string& criterion_text,
                          const std::vector<std::string>& exclude, const Simulation& simulation,
                          const std::optional<std::string>& out_dir, const std::string& formats) {
  std::optional<report::Document> document;
  report::WriteSummary written;
  {
    py::gil_scoped_release release;
    const report::OutputFormats output = report::parse_formats(formats);
    const stats::Criterion criterion = stats::parse_criterion(criterion_text);
    if (criterion.kind == stats::CriterionKind::balance && !simulation.enabled)
      throw UsageError("criterion 'balance' ranks the placements by the balance simulation: add simulate=True");
    stats::Manifest manifest = stats::read_manifest(manifest_path);
    stats::exclude_recordings(manifest, exclude);
    // As placement-compare --simulate: the robot and gyro noise from the arguments, else the manifest's entries.
    std::optional<report::PlacementSimulation> setup;
    std::optional<sim::Plant> plant;
    if (simulation.enabled) {
      setup.emplace();
      setup->controllers = report::controller_choices(simulation.controller, format_number(simulation.rate_hz),
                                                      simulation.delay);
      setup->monte_carlo.runs = simulation.runs;
      setup->monte_carlo.duration = simulation.duration_s;
      setup->monte_carlo.confidence = confidence;
      setup->monte_carlo.threads = simulation.threads;
      const report::SimulationSource source =
          report::simulation_source(manifest, simulation.plant, simulation.gyro_noise);
      setup->plant_file = source.plant;
      setup->gyro = source.gyro;
      plant.emplace(sim::load_plant(setup->plant_file));
      report::require_angle_in_degrees(manifest.signal_units);
    }
    const stats::PlacementSet set = stats::load_placement_set(manifest);
    stats::PlacementStatsOptions options;
    options.confidence = confidence;
    const stats::PlacementStats stats = stats::analyse(set, options);
    std::optional<report::PlacementPrediction> prediction;
    if (plant) prediction = report::simulate_placements(stats, *plant, *setup);
    const auto recommendations = criterion.kind == stats::CriterionKind::balance
                                     ? sim::recommend_balance(prediction->predictions.front(), stats, options.bootstrap)
                                     : stats::recommend(stats, criterion, options.bootstrap);
    report::Provenance provenance;
    provenance.manifest = manifest_path;
    provenance.tool_version = "imutk (Python) " IMUTK_VERSION;
    provenance.command_line = "imutk.placement_study('" + manifest_path + "')";
    document.emplace(report::placement_document(set, stats, recommendations, provenance, options.quality));
    if (prediction) report::add_prediction_section(*document, stats, *prediction, *setup);
    if (out_dir) written = report::write_report(*document, *out_dir, output);
  }
  py::list files;
  for (const auto& file : written.files) files.append(file.string());
  return py::make_tuple(to_python(document->results), files);
}

}  // namespace

void register_placement(py::module_& module) {
  module.def(
      "placement_study",
      [](const std::string& manifest, double confidence, const std::string& criterion,
         const std::vector<std::string>& exclude, bool simulate, const std::string& plant,
         const std::string& gyro_noise, const std::string& controller, double rate_hz, int delay, int runs, double duration_s, std::size_t threads,
         const std::optional<std::string>& out_dir, const std::string& formats) {
        return placement_study(manifest, confidence, criterion, exclude,
                               {simulate, plant, gyro_noise, controller, rate_hz, duration_s, runs, delay, threads}, out_dir,
                               formats);
      },
      py::arg("manifest"), py::arg("confidence"), py::arg("criterion"), py::arg("exclude"), py::arg("simulate"),
      py::arg("plant"), py::arg("gyro_noise"), py::arg("controller"), py::arg("rate_hz"), py::arg("delay"), py::arg("runs"),
      py::arg("duration_s"), py::arg("threads"), py::arg("out_dir"), py::arg("formats"),
      "placement-compare's analysis of a manifest: (results.json document, files written).");
}

}  // namespace imutk::python
