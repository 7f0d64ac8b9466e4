// placement-compare's results.json as qr-tune and balance-sim read it (kalman::parse_placement_results).
#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "imutk/kalman/tuning_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  imutk::fuzz::refuse_or_accept([&] {
    try {
      (void)imutk::kalman::parse_placement_results(imutk::fuzz::text(data, size), "fuzz/results.json");
    } catch (const nlohmann::json::exception&) {
      // Finding #13 (issue 14), as in noise_fit_fuzz.cpp.
    }
  });
  return 0;
}
