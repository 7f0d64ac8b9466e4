#pragma once
// CRC-32 (the IEEE 802.3 / zlib polynomial, as MCAP's chunk and data CRCs use it), continuing `crc` as zlib's
// crc32() and libdeflate_crc32() do (0 to start). On CPUs with VPCLMULQDQ and AVX-512 the bytes are folded 256 at a
// time by carry-less multiplication (Gopal et al., "Fast CRC Computation for Generic Polynomials Using PCLMULQDQ
// Instruction", Intel, 2009, on 512-bit registers); elsewhere, and for short runs, libdeflate's CRC is used.
#include <cstddef>
#include <cstdint>

namespace imutk::io::detail {

[[nodiscard]] std::uint32_t crc32(std::uint32_t crc, const char* data, std::size_t size) noexcept;

}  // namespace imutk::io::detail
