// The noise-fit JSON allan-variance writes (noise::read_fit_file, as qr-tune reads it), what balance-sim takes
// from it, and the noise fit itself on the curves it holds: short, degenerate and hostile curves (one point,
// constant, a handful of taus, absurd edf) must be fitted or refused with a typed error, never crash (issue 19).
#include "fuzz_support.hpp"
#include "imutk/noise/fit.hpp"
#include "imutk/noise/fit_file.hpp"
#include "imutk/sim/sensors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  imutk::fuzz::refuse_or_accept([&] {
    const imutk::noise::FitFile file = imutk::noise::read_fit_file(imutk::fuzz::text(data, size), "fuzz.json");
    (void)file.context().poor_fits();
    for (const auto& model : file.models())
      imutk::fuzz::refuse_or_accept([&] { (void)imutk::sim::gyro_noise_from_fit(model, {}); });
    for (const auto& result : file.results)
      if (result.curve.points.size() <= 64)  // a real curve has at most about 40 octaves; keep each input fast
        imutk::fuzz::refuse_or_accept(
            [&] { (void)imutk::noise::fit(result.curve, imutk::noise::FitOptions::real_sensor()); });
  });
  return 0;
}
