#pragma once
// True in the AddressSanitizer build of scripts/test.sh, where a statistical study runs 10-20x slower than in
// Release: there it takes its short variant (fewer seeds, with the binomial bands that follow from the count), and
// the full study runs in the release suite (issue 25: CI time).
namespace imutk::test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool sanitized_build = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool sanitized_build = true;
#else
inline constexpr bool sanitized_build = false;
#endif
#else
inline constexpr bool sanitized_build = false;
#endif

}  // namespace imutk::test
