#pragma once
// The Haar wavelet variance of a rate channel at dyadic scales (D. B. Percival and A. T. Walden, "Wavelet Methods
// for Time Series Analysis", 2000, ch. 8), the input of the GMWM estimator (noise/gmwm.hpp).
//  - Level j (j = 1, 2, ...) has the MODWT Haar filter of width L_j = 2^j: W_{j,t} = (mean of the last m samples -
//    mean of the m before) / 2 with m = 2^(j-1), the scale tau_j = m tau0 [s]. The unbiased estimator averages
//    W_{j,t}^2 over the M_j = N - L_j + 1 coefficients free of the boundary, so nu^2(tau) = sigma^2_OAVAR(tau) / 2
//    exactly, estimator for estimator (the overlapping Allan variance at the same tau).
//  - Bounds: chi-square with P&W's eta_3 = max(M_j / 2^j, 1) degrees of freedom (their eq. 313c).
//  - The estimator's asymptotic covariance for a Gaussian process of spectrum S (P&W section 8.3, with the
//    cross-scale form of the same argument): Cov(nu_j^2, nu_k^2) = (2 / max(M_j, M_k)) int_{-1/2}^{1/2}
//    |H_j(f)|^2 |H_k(f)|^2 S(f)^2 df, |H_j(f)|^2 = sin^4(pi f m) / (m sin(pi f))^2 the Haar filter's squared gain.
//    Summed on a log-spaced frequency grid dense enough (1024 points per octave) that the oscillating gains are
//    sampled at pseudo-random phases where they are not resolved.
//  - Robust variant (option): the median of W_{j,t}^2 over the coefficients, divided by the median of chi^2_1
//    (0.45494), which is nu^2 for Gaussian coefficients and moves by at most one rank per outlier, where the mean of
//    squares moves by the outlier's square (the median-type estimator of scale, simpler and less efficient than the
//    M-estimators of Guerrier, Molinari and co-authors' robust GMWM). Its asymptotic relative efficiency at the
//    normal is 8 f(q)^2 q^2 = 0.3675 (q the median and f the density of chi^2_1) for independent coefficients (the
//    MAD's), so its variance is taken as the mean's / 0.3675: the bounds' degrees of freedom and the Gaussian
//    covariance below are scaled by it. For the correlated coefficients of a level that is conservative: the lag
//    terms of the median's variance are the mean's to second order in their correlation (the indicator's Hermite
//    coefficient -2 sqrt(q) phi(sqrt(q)) gives 2 rho_h^2 nu^4 per lag), so only its lag-0 term is 1/0.3675 larger;
//    measured on 400 repeated logs the scaling overstates the variance by 1.26x (level 1) to 2x (level 7), and the
//    second-order form (the mean's plus 2 nu^4 (1/0.3675 - 1) / M_j) understates it by up to 1.45x
//    (WaveletVariance.RobustCovarianceBracketsTheScatterOfRepeatedLogs). The exact one needs the bivariate-normal
//    probabilities summed over the lags and is not done; the GMWM's parametric bootstrap, gmwm_bootstrap.hpp,
//    re-estimates with the same estimator.
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace imutk::allan {

struct WaveletLevel {
  int level = 0;        // j
  long width = 0;       // L_j = 2^j samples
  double tau = 0.0;     // tau_j = 2^(j-1) tau0 [s]
  long coefficients = 0;  // M_j
  double variance = 0.0;  // nu^2 [u^2]
  double edf = 0.0;       // eta_3
  double lo = 0.0, hi = 0.0;  // bounds of nu^2 at the requested confidence
};

struct WaveletVarianceOptions {
  double confidence = 0.95;  // two-sided level of [lo, hi]
  long min_coefficients_per_width = 2;  // the last level keeps M_j >= this times L_j (enough averages to mean something)
  bool robust = false;                  // the median-type estimator above instead of the mean of squares
};

// The robust estimator's asymptotic relative efficiency at the normal (independent coefficients).
inline constexpr double robust_efficiency = 0.3675;

struct WaveletVariance {
  double tau0 = 0.0;  // sample interval [s]
  long samples = 0;   // N
  bool robust = false;  // made with the robust estimator (its covariance is the mean's / robust_efficiency)
  std::vector<WaveletLevel> levels;  // ascending j
};

// `breaks`: the gaps, as io::ImuLog::breaks (a gap lies between samples k-1 and k): the levels pool the
// coefficients of every segment between them (M_j their total; none straddles a gap), the same estimator per
// segment weighted by its coefficient count. Throws UsageError for a rate that is not positive, a confidence outside
// (0, 1) or breaks that do not ascend strictly inside the samples, InputError when fewer than 8 samples, a non-finite
// sample, or no segment long enough for a level.
[[nodiscard]] WaveletVariance haar_wavelet_variance(std::span<const double> samples, double rate_hz,
                                                    const WaveletVarianceOptions& options = {},
                                                    std::span<const std::size_t> breaks = {});

// The squared gain |H_j(f)|^2 of the level with m = 2^(j-1) at f [cycles per sample], f in (0, 1/2].
[[nodiscard]] double haar_squared_gain(long m, double f);

// The Gaussian asymptotic covariance of the estimates (row-major, levels x levels) for a process of two-sided
// spectrum `spectrum(f)` [u^2 per cycle per sample], f in (0, 1/2]; a random walk's 1/f^2 pseudo-spectrum is
// allowed (the Haar gain's f^2 at zero keeps every integral finite).
[[nodiscard]] std::vector<double> gaussian_covariance(const WaveletVariance& wv,
                                                      const std::function<double(double)>& spectrum);

}  // namespace imutk::allan
