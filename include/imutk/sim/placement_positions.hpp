#pragma once
// Where each placement of a study sits on the body, for a manifest that does not say (the founding study's
// placements.json names placements only). The project ships one for the thesis cube
// (data/thesis/positions.json); each position carries its source, which the report repeats. Format, schema_version 1:
//   {"schema_version": 1, "name": "...", "frame": "...",
//    "placements": {"A": {"position_m": [x, y, z], "source": "..."}, ...}}
// Coordinates in metres in lever_arm.hpp's body frame (x, y in the plane of the model, z along the pivot edge).
// Every key is checked: an unknown one is an InputError naming its path.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace imutk::sim {

inline constexpr int positions_file_schema_version = 1;

struct PlacementPosition {
  std::string placement;
  std::array<double, 3> position_m{};
  std::string source;
};

struct PlacementPositions {
  std::string file;  // as given
  std::string name, frame;
  std::vector<PlacementPosition> placements;
  // The entry of that placement, or nullptr.
  [[nodiscard]] const PlacementPosition* find(const std::string& placement) const;
};

// Throws IoError (unreadable) or InputError (malformed, unknown key, not three finite numbers).
[[nodiscard]] PlacementPositions load_positions(const std::filesystem::path& path);

}  // namespace imutk::sim
