// placement-compare's results.json as qr-tune and balance-sim read it (report::read_placement_results).
#include "fuzz_support.hpp"
#include "imutk/stats/placement_results_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  imutk::fuzz::refuse_or_accept(
      [&] { (void)imutk::stats::read_placement_results(imutk::fuzz::text(data, size), "fuzz/results.json"); });
  return 0;
}
