// Delimited text logs (io::parse_text): header and unit detection, delimiters, time columns, the finishing step.
#include "fuzz_support.hpp"
#include "imutk/io/reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input = imutk::fuzz::text(data, size);
  for (const bool accept_gaps : {false, true}) {
    imutk::fuzz::refuse_or_accept([&] {
      imutk::io::ReadOptions options;
      options.accept_gaps = accept_gaps;
      (void)imutk::io::parse_text(input, "fuzz.csv", options);
    });
  }
  return 0;
}
