#pragma once
// The parametric bootstrap of the GMWM's uncertainties (issue 20: "asymptotic, or parametric bootstrap when it is
// not"; B. Efron and R. J. Tibshirani, "An Introduction to the Bootstrap", 1993, ch. 6): logs of the same length
// and gaps are drawn from the fitted model (gmwm_simulate), each is estimated as the data were (the same terms,
// levels and weights Omega, gmwm.hpp), and a parameter's sigma is half the 95.45 % quantile of the replicates'
// distances |estimate - fitted value| (so that value +- 2 sigma holds that share of the replicates; for a normal
// distribution about the fitted value, its sigma), times sqrt(max(1, reduced chi^2)) as the asymptotic sigma.
// Distances from the fitted value rather than the replicates' own spread so that the sigma holds the estimator's bias
// at this length. A quantile rather than their rms (issue 20) because a few replicates ending on a limit of the fit's
// range (a low-pass above Nyquist that the data barely tell from none) dominated the rms: on EPFL 2 of 100 made it 5x
// the others' spread. The 2-sigma quantile rather than the 1-sigma one (68.27 %, or half the 16-84 % range) because the
// intervals are used at 2 sigma and the estimates of weak terms on short logs are skewed: with the 1-sigma quantile K
// at 10^4 samples (bias +480 %) was covered on 81 % of the seeds (gmwm_bootstrap_study_test), with this one as with
// the rms.
// One-sided intervals: where more than 2.28 % of the replicates (the tail of a 2-sigma interval) end on the same limit
// of the fit's range, that side of the interval is the limit itself, and the parameter is only bounded from the other
// side: the bound is the replicates' 2.28 % quantile (value >= bound, upper limit) or 97.72 % quantile (value <=
// bound); the outputs say so instead of value +- sigma. The low-pass study (test/noise/gmwm_lowpass_study_test.cpp)
// measures it. Omega is kept fixed, not re-estimated per replicate: the second step of the efficient estimator changes
// the estimates far less than their spread and would double the cost. Replicates are independent tasks on core/parallel
// with seeds seed + r, so the result does not depend on the thread count. Where the asymptotic covariance is not
// honest: the coverage studies (test/noise/gmwm_bootstrap_study_test.cpp, gmwm_lowpass_study_test.cpp) measure both,
// and gmwm_trust.hpp decides from them when the bootstrap is used.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "imutk/allan/wavelet_variance.hpp"
#include "imutk/noise/gmwm.hpp"

namespace imutk::noise {

struct GmwmBootstrapOptions {
  int replicates = 100;     // the sigmas' own relative error is about 1/sqrt(2 replicates): 7 %
  std::uint64_t seed = 20;  // replicate r draws with seed + r
  std::size_t threads = 0;  // 0: core/parallel's default
};

// One parameter's two uncertainties (1 sigma, the model's units).
struct GmwmParameterSigma {
  Term term = Term::N;
  std::size_t parameter = 0;  // index in the term's parameters (GM: 0 sigma, 1 correlation time)
  double asymptotic = 0.0;    // 0 where the asymptotic covariance was singular
  double bootstrap = 0.0;
  int replicates = 0;  // replicates that estimated it (an AR(1) time is not estimated where its process vanished)
  int line = -1;       // >= 0: the amplitude of the model's sinusoid of this index (term and parameter unused)
  int at_limit = 0;    // replicates whose estimate ended on a limit of the fit's range
  // upper: the 2-sigma interval reaches the upper limit, and only value >= bound is known; lower: value <= bound.
  RangeLimit one_sided = RangeLimit::none;
  double bound = 0.0;
};

struct GmwmBootstrap {
  int replicates = 0, failed = 0;  // failed: the replicates whose estimation threw (left out)
  std::uint64_t seed = 0;
  std::vector<GmwmParameterSigma> parameters;  // in the model's term order
};

// The bootstrap of `fit`, estimated from `wv` (of `samples` samples with `breaks`, as haar_wavelet_variance) with
// `options` and `weights`. Throws ComputationError when fewer than half the replicates can be estimated.
[[nodiscard]] GmwmBootstrap gmwm_bootstrap(const allan::WaveletVariance& wv, std::span<const std::size_t> breaks,
                                           const GmwmFit& fit, const GmwmOptions& options, const GmwmWeights& weights,
                                           const allan::WaveletVarianceOptions& wavelet,
                                           const GmwmBootstrapOptions& bootstrap = {});

// `model` with every sigma replaced by the bootstrap's.
[[nodiscard]] NoiseModel with_bootstrap_sigmas(NoiseModel model, const GmwmBootstrap& bootstrap);

}  // namespace imutk::noise
