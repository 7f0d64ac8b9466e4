// The noise-fit JSON allan-variance writes (noise::read_fit_file, as qr-tune reads it), and what balance-sim takes
// from it.
#include "fuzz_support.hpp"
#include "imutk/noise/fit_file.hpp"
#include "imutk/sim/sensors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  imutk::fuzz::refuse_or_accept([&] {
    const imutk::noise::NoiseFitFile file = imutk::noise::read_fit_file(imutk::fuzz::text(data, size), "fuzz.json");
    (void)file.context.poor_fits();
    for (const auto& model : file.models)
      imutk::fuzz::refuse_or_accept([&] { (void)imutk::sim::gyro_noise_from_fit(model, {}); });
  });
  return 0;
}
