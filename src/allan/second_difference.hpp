#pragma once
// The OADEV hot loop, shared by the estimators and the one-sweep OADEV (allan/oadev_sweep.hpp).
#include <cstddef>

// Built for AVX-512 and AVX2 as well as the baseline; the loader picks the widest the CPU has (GCC target_clones).
#define IMUTK_WIDE_KERNEL __attribute__((target_clones("avx512f", "avx2", "default")))

namespace imutk::allan {

// Sum of squared second differences x[i+2s] - 2x[i+s] + x[i] for i = 0 .. count-1.
double second_difference_energy(const double* x, std::ptrdiff_t s, std::ptrdiff_t count);
// The same at four steps s[0..3] at once, into out[0..3], each bit for bit the one-step function's.
void second_difference_energies(const double* x, const long s[4], std::ptrdiff_t count, double out[4]);

}  // namespace imutk::allan
