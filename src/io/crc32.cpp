#include "crc32.hpp"

#include <libdeflate.h>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace imutk::io::detail {
namespace {

#if defined(__x86_64__)

// x^n mod P for the CRC-32 polynomial P = 0x104C11DB7, bit d of the result the coefficient of x^d.
constexpr std::uint64_t x_power_mod_p(unsigned n) {
  std::uint64_t r = 1;
  for (unsigned i = 0; i < n; ++i) {
    r <<= 1;
    if (r >> 32) r ^= 0x104C11DB7u;
  }
  return r;
}

// A polynomial of degree < 32 as a bit-reflected 64-bit operand: the coefficient of x^d in bit 63 - d.
constexpr std::uint64_t reflected(std::uint64_t polynomial) {
  std::uint64_t r = 0;
  for (unsigned d = 0; d < 32; ++d)
    if ((polynomial >> d) & 1) r |= std::uint64_t{1} << (63 - d);
  return r;
}

// The multipliers that move a 16-byte lane `bits` further along the message. In the reflected bit order the lane's
// first 8 bytes are the high half, L = lo * x^64 + hi, so L * x^bits = lo * x^(64+bits) + hi * x^bits, each power
// reduced mod P; carry-less multiplication of reflected operands yields the product times x^-1, hence the -1.
struct Fold {
  std::uint64_t low, high;
};
constexpr Fold fold_by(unsigned bits) {
  return {reflected(x_power_mod_p(64 + bits - 1)), reflected(x_power_mod_p(bits - 1))};
}

__attribute__((target("avx512f,vpclmulqdq"))) __m512i fold_constant(Fold k) {
  return _mm512_set_epi64(static_cast<long long>(k.high), static_cast<long long>(k.low), static_cast<long long>(k.high),
                          static_cast<long long>(k.low), static_cast<long long>(k.high), static_cast<long long>(k.low),
                          static_cast<long long>(k.high), static_cast<long long>(k.low));
}

// Every lane of `value` moved along by the fold `k` stands for, added (xor) to `data`.
__attribute__((target("avx512f,vpclmulqdq"))) __m512i fold(__m512i value, __m512i k, __m512i data) {
  return _mm512_ternarylogic_epi64(_mm512_clmulepi64_epi128(value, k, 0x00), _mm512_clmulepi64_epi128(value, k, 0x11),
                                   data, 0x96);
}

__attribute__((target("pclmul,sse4.1"))) __m128i fold(__m128i value, __m128i k, __m128i data) {
  return _mm_xor_si128(_mm_xor_si128(_mm_clmulepi64_si128(value, k, 0x00), _mm_clmulepi64_si128(value, k, 0x11)), data);
}

// Kept whole: one pass of folding, from four 64-byte accumulators down to one 16-byte lane, each step a line or
// two. At least 256 bytes. What is left (that lane and the last < 16 bytes) has the CRC of the whole message, the
// first 4 bytes having been inverted as the CRC's initial value requires; libdeflate finishes it.
__attribute__((target("avx512f,avx512dq,vpclmulqdq,pclmul,sse4.1"))) std::uint32_t crc32_folded(std::uint32_t crc,
                                                                                                const char* data,
                                                                                                std::size_t size) {
  const __m512i by_2048 = fold_constant(fold_by(2048)), by_512 = fold_constant(fold_by(512));
  __m512i acc[4];
  for (int i = 0; i < 4; ++i) acc[i] = _mm512_loadu_si512(data + 64 * i);
  acc[0] =
      _mm512_xor_si512(acc[0], _mm512_set_epi32(0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, static_cast<int>(~crc)));
  std::size_t at = 256;
  for (; size - at >= 256; at += 256)
    for (int i = 0; i < 4; ++i) acc[i] = fold(acc[i], by_2048, _mm512_loadu_si512(data + at + 64 * i));
  __m512i folded = fold(fold(fold(acc[0], by_512, acc[1]), by_512, acc[2]), by_512, acc[3]);
  for (; size - at >= 64; at += 64) folded = fold(folded, by_512, _mm512_loadu_si512(data + at));
  // Lanes 0, 1, 2 moved on by 384, 256, 128 bits onto lane 3.
  const Fold k384 = fold_by(384), k256 = fold_by(256), k128 = fold_by(128);
  const __m512i to_last = _mm512_set_epi64(0, 0, static_cast<long long>(k128.high), static_cast<long long>(k128.low),
                                           static_cast<long long>(k256.high), static_cast<long long>(k256.low),
                                           static_cast<long long>(k384.high), static_cast<long long>(k384.low));
  const __m512i moved = fold(folded, to_last, _mm512_setzero_si512());
  __m128i lane =
      _mm_xor_si128(_mm_xor_si128(_mm512_extracti64x2_epi64(moved, 0), _mm512_extracti64x2_epi64(moved, 1)),
                    _mm_xor_si128(_mm512_extracti64x2_epi64(moved, 2), _mm512_extracti64x2_epi64(folded, 3)));
  const __m128i by_128 = _mm_set_epi64x(static_cast<long long>(k128.high), static_cast<long long>(k128.low));
  for (; size - at >= 16; at += 16)
    lane = fold(lane, by_128, _mm_loadu_si128(reinterpret_cast<const __m128i*>(data + at)));
  alignas(16) char last[16];
  _mm_store_si128(reinterpret_cast<__m128i*>(last), lane);
  // The lane is message bytes whose initial inversion is done: libdeflate's own inversion of 0xffffffff is 0.
  const std::uint32_t through_lane = libdeflate_crc32(0xffffffffu, last, sizeof last);
  return libdeflate_crc32(through_lane, data + at, size - at);
}

bool can_fold() {
  static const bool supported = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                                __builtin_cpu_supports("vpclmulqdq") && __builtin_cpu_supports("pclmul");
  return supported;
}

#endif

}  // namespace

std::uint32_t crc32(std::uint32_t crc, const char* data, std::size_t size) noexcept {
#if defined(__x86_64__)
  if (size >= 256 && can_fold()) return crc32_folded(crc, data, size);
#endif
  return libdeflate_crc32(crc, data, size);
}

}  // namespace imutk::io::detail
