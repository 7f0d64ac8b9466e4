// The noise-fit JSON allan-variance writes (kalman::parse_noise_fit), and what balance-sim takes from it.
#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "imutk/kalman/tuning_io.hpp"
#include "imutk/sim/sensors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  imutk::fuzz::refuse_or_accept([&] {
    try {
      for (const auto& model : imutk::kalman::parse_noise_fit(imutk::fuzz::text(data, size), "fuzz.json"))
        imutk::fuzz::refuse_or_accept([&] { (void)imutk::sim::gyro_noise_from_fit(model, {}); });
    } catch (const nlohmann::json::exception&) {
      // Finding #13, owned by issue 14: nlohmann's type and range errors escape these readers (exit 1) until its
      // JSON-reading helper maps them to InputError. Tolerated here so that the other findings stay visible.
    }
  });
  return 0;
}
