#pragma once
// The sums that the lag-1 method's least-squares trend is made of (allan/noise_id.hpp), accumulated term by term:
// one definition for the one-sweep OADEV's gathering loop (oadev_sweep.cpp) and the lag-1 method's own pass
// (noise_id.cpp), so that both add the same terms in the same order and their sums agree to the bit.
namespace imutk::allan {

// The sums u^q (q = 0..4) and z u^q (q = 0..2): the loop's own reduction variables, by reference, so that they stay
// eight plain doubles in its `omp simd reduction` clause (a struct with a user-defined reduction vectorised in one
// of the two loops only, and combined its lanes in another order). add() inlines to the eight additions.
struct TrendTerm {
  double &u0, &u1, &u2, &u3, &u4, &z0, &z1, &z2;
  void add(double u, double z) const {
    const double uu = u * u;
    u0 += 1.0;
    u1 += u;
    u2 += uu;
    u3 += uu * u;
    u4 += uu * uu;
    z0 += z;
    z1 += u * z;
    z2 += uu * z;
  }
};

}  // namespace imutk::allan
