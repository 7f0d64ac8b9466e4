// Placement manifests (stats::parse_manifest): json_input's strict builder with number text and depth limit, paths,
// printed decimals, io's reading keys, the schema walk.
#include "fuzz_support.hpp"
#include "imutk/stats/manifest.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  imutk::fuzz::refuse_or_accept(
      [&] { (void)imutk::stats::parse_manifest(imutk::fuzz::text(data, size), "fuzz/manifest.json"); });
  return 0;
}
