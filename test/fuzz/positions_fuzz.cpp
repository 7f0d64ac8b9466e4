// Placement positions files (sim::load_positions): every key checked, three finite coordinates per placement, and
// the lookup the report makes by placement name.
#include "fuzz_support.hpp"
#include "imutk/sim/placement_positions.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = imutk::fuzz::scratch_file(imutk::fuzz::text(data, size), ".json");
  imutk::fuzz::refuse_or_accept([&] {
    const imutk::sim::PlacementPositions positions = imutk::sim::load_positions(path);
    for (const imutk::sim::PlacementPosition& p : positions.placements) (void)positions.find(p.placement);
  });
  return 0;
}
