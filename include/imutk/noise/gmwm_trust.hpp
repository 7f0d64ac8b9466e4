#pragma once
// When the GMWM's asymptotic sigmas (gmwm.hpp) can be trusted, decided from the data instead of from the log's
// length (issue 20). The delta-method sigma rests on two approximations: that the wavelet variance at the levels
// which determine a parameter is close to normal, and that the model is close to linear in ln(parameter) over its
// own 2-sigma interval. The first fails where those levels hold few independent coefficients (nu_hat_j is then a
// skewed chi-square of eta_j degrees of freedom: a 60 s process in a 100 s log), the second where the relative
// sigma is large. So a parameter's asymptotic sigma is trusted when
//   coefficients >= min_coefficients  (GmwmFit::coefficients: eta of the levels, weighted by its information), and
//   sigma / value <= max_relative_sigma,
// and, for the low-pass LP, its bandwidth f_c <= max_filter_nyquist x the Nyquist frequency 1/(2 tau0); and a fit's
// when every parameter reported as value +- sigma is (a parameter on a limit has none to judge) and its covariance
// is regular. The filter's rule is not local: the sampled filter is an AR(1) with phi = exp(-pi f_c / f_Nyquist),
// whose trace in the wavelet variance fades exponentially as f_c grows, so the objective flattens towards "no filter"
// (f_c at its upper limit) on one side only; a delta-method sigma of ln f_c cannot see that, however many coefficients
// there are. The thresholds are the coverage studies' (test/noise/gmwm_bootstrap_study_test.cpp;
// gmwm_lowpass_study_test.cpp for the filter, whose table is in the README).
#include <cstddef>
#include <string>
#include <vector>

#include "imutk/noise/gmwm.hpp"

namespace imutk::noise {

struct GmwmTrustOptions {
  double min_coefficients = 50.0;
  double max_relative_sigma = 0.2;
  double max_filter_nyquist = 1.0;  // a filter above Nyquist: the low-pass study's breakdown is at 1.2-3 x
};

struct GmwmParameterTrust {
  Term term = Term::N;
  std::size_t parameter = 0;    // index in the term's parameters (GM: 0 sigma, 1 correlation time)
  double relative_sigma = 0.0;  // asymptotic sigma / value
  double coefficients = 0.0;
  bool trusted = false;
  int line = -1;  // >= 0: the amplitude of the model's sinusoid of this index (term and parameter unused)
};

// "N", "GM tau_c", "SIN 0.56 Hz": how the outputs name a parameter of the diagnostic or of the bootstrap.
[[nodiscard]] std::string gmwm_parameter_name(const NoiseModel& model, Term term, std::size_t parameter, int line);

struct GmwmTrust {
  bool trusted = false;
  std::vector<GmwmParameterTrust> parameters;  // the model's parameters reported as value +- sigma, in its order
  std::string reason;                          // why not ("" when trusted), naming the parameters
};

// The diagnostic of `fit` (its asymptotic sigmas, before any bootstrap replaces them).
[[nodiscard]] GmwmTrust asymptotic_trust(const GmwmFit& fit, const GmwmTrustOptions& options = {});

}  // namespace imutk::noise
