// Plant files (sim::load_plant) and the plant built from them (its validation and linearisation).
#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "imutk/sim/plant.hpp"
#include "imutk/sim/plant_parameters.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = imutk::fuzz::scratch_file(imutk::fuzz::text(data, size), ".json");
  imutk::fuzz::refuse_or_accept([&] {
    try {
      const imutk::sim::Plant plant(imutk::sim::load_plant(path));
      (void)plant.linearize();
    } catch (const nlohmann::json::exception&) {
      // Finding #13 (issue 14), as in noise_fit_fuzz.cpp.
    }
  });
  return 0;
}
