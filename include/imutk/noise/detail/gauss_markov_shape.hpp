#pragma once
// Implementation of noise::gauss_markov_shape (included by model.hpp).
#include <cmath>

namespace imutk::noise {

template <typename T>
T gauss_markov_shape(const T& x) {
  using std::exp;
  if (x < 0.5) {
    // Taylor series: g(x) = sum_{n>=3} (-1)^n (4 - 2^n) / n! x^{n-2}; terms beyond n = 22 are below 1e-18 here.
    constexpr int last = 22;
    double coefficients[last + 1] = {};
    double factorial = 1.0, power_of_two = 1.0;
    for (int n = 1; n <= last; ++n) {
      factorial *= n;
      power_of_two *= 2.0;
      coefficients[n] = ((n % 2 == 0) ? 1.0 : -1.0) * (4.0 - power_of_two) / factorial;
    }
    T sum = T(coefficients[last]);
    for (int n = last - 1; n >= 3; --n) sum = sum * x + coefficients[n];
    return sum * x;  // the n = 3 term is c_3 x
  }
  return (2.0 * x - 3.0 + 4.0 * exp(-x) - exp(-2.0 * x)) / (x * x);
}

namespace detail {

// h(x) = x - 1 + e^{-x}, by its Taylor series where the closed form cancels.
template <typename T>
T shifted_exponential(const T& x) {
  using std::expm1;
  if (x < 0.1) {
    T sum(0.0);
    T power = x * x;
    double factorial = 2.0;
    for (int n = 2; n <= 12; ++n) {
      sum += ((n % 2 == 0) ? 1.0 : -1.0) * power / factorial;
      power = power * x;
      factorial *= n + 1;
    }
    return sum;
  }
  return x + expm1(-x);
}

}  // namespace detail

template <typename T>
T filtered_white_variance(const T& n, const T& time_constant, double tau, double tau0) {
  using std::exp;
  using std::expm1;
  const double m = tau / tau0;
  const T a = tau0 / time_constant;
  const T phi = exp(-a);
  const T u = -expm1(-a);  // 1 - phi
  // sum_{k<m} (m - k) phi^k = phi [m (1 - phi) - (1 - phi^m)] / (1 - phi)^2 = phi [h(m a) - m h(a)] / u^2
  const auto d = [&](double mm) {
    return mm + 2.0 * phi * (detail::shifted_exponential(T(mm) * a) - mm * detail::shifted_exponential(a)) / (u * u);
  };
  const T s2 = n * n * u / (tau0 * (2.0 - u));
  return s2 * (4.0 * d(m) - d(2.0 * m)) / (2.0 * m * m);
}

}  // namespace imutk::noise
