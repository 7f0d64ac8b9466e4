// gzip and zstd text logs (io::read_compressed_text: streams cut short or corrupt, then the text reader).
#include "fuzz_support.hpp"
#include "imutk/io/reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = imutk::fuzz::scratch_file(imutk::fuzz::text(data, size), ".csv.gz");
  imutk::fuzz::refuse_or_accept([&] { (void)imutk::io::read_compressed_text(path); });
  return 0;
}
