#include "imutk/sim/placement_positions.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string_view>

#include "imutk/core/atomic_file.hpp"
#include "imutk/core/json_input.hpp"

namespace imutk::sim {
using json_input::only_keys;

const PlacementPosition* PlacementPositions::find(const std::string& placement) const {
  for (const PlacementPosition& p : placements)
    if (p.placement == placement) return &p;
  return nullptr;
}

PlacementPositions load_positions(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  return json_input::read(text, path.string(), [&](const json_input::Node& root) {
    (void)json_input::schema_version(root, positions_file_schema_version, "positions");
    only_keys(root, {"schema_version", "name", "frame", "placements"});
    PlacementPositions out;
    out.file = path.string();
    out.name = root.string_or("name", "");
    out.frame = root.string_or("frame", "");
    const json_input::Node placements = root.at("placements");
    if (!placements.value().is_object() || placements.value().empty()) placements.fail("expected an object of placements");
    for (const auto& item : placements.value().items()) {
      const json_input::Node entry = placements.at(item.key());
      only_keys(entry, {"position_m", "source"});
      const json_input::Node position = entry.at("position_m");
      if (position.size() != 3) position.fail("expected [x, y, z] in metres");
      PlacementPosition p{item.key(), {}, entry.string_or("source", "")};
      for (std::size_t k = 0; k < 3; ++k) {
        p.position_m[k] = position[k].number();
        if (!std::isfinite(p.position_m[k])) position[k].fail("expected a finite number of metres");
      }
      out.placements.push_back(std::move(p));
    }
    return out;
  });
}

}  // namespace imutk::sim
