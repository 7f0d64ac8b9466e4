#pragma once
// The report's placement-map section (placement-compare --simulate --map): where the balance predicts the IMU
// should go, how sure that is, and how the field behind it was made; results.json's "placement_map".
#include <string>

#include "imutk/report/document.hpp"
#include "imutk/sim/placement_map.hpp"
#include "imutk/sim/vibration_field.hpp"

namespace imutk::report {

// `key` tells the sections and results of several controllers apart ("" for the first).
void add_map_section(Document& document, const sim::PlacementMap& map, const sim::VibrationField& field,
                     const std::string& key);

}  // namespace imutk::report
