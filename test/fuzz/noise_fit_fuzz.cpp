// The noise-fit JSON allan-variance writes (noise::read_noise_fit, and read_noise_fit_context as qr-tune reads it),
// and what balance-sim takes from it.
#include "fuzz_support.hpp"
#include "imutk/noise/fit_file.hpp"
#include "imutk/sim/sensors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  imutk::fuzz::refuse_or_accept([&] {
    for (const auto& model : imutk::noise::read_noise_fit(imutk::fuzz::text(data, size), "fuzz.json"))
      imutk::fuzz::refuse_or_accept([&] { (void)imutk::sim::gyro_noise_from_fit(model, {}); });
  });
  imutk::fuzz::refuse_or_accept([&] {
    (void)imutk::noise::read_noise_fit_context(imutk::fuzz::text(data, size), "fuzz.json").poor_fits();
  });
  return 0;
}
