// MAT files (io::read_mat: the header check, then matio): v4, v5 and v7.3 headers, variables and layouts.
#include "fuzz_support.hpp"
#include "imutk/io/reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = imutk::fuzz::scratch_file(imutk::fuzz::text(data, size), ".mat");
  imutk::fuzz::refuse_or_accept([&] { (void)imutk::io::read_mat(path); });
  return 0;
}
