#pragma once
// The accelerometer-angle noise over the body, interpolated from the placements that were measured with a position.
//
// Why an interpolation and not a physical decay from the motor: in the founding study the field does not fall
// with the distance from the motor (E, beside the motor, is the quietest at 0.42 deg; A, at the outer corner beside
// the wheel, the loudest at 0.92 deg), as plate modes of a frame excited through its mounts need not. So the field
// is learnt from the measurements: Gaussian-process regression (kriging) of the log of each placement's pooled std
// over the cross-section (Rasmussen & Williams, "Gaussian Processes for Machine Learning", 2006, ch. 2 and 5;
// universal kriging's constant unknown mean, eq. 2.42), with
//   - a squared-exponential covariance s^2 exp(-d^2 / (2 l^2)), l and s chosen by the restricted marginal
//     likelihood on a grid (a handful of placements cannot pin them down finer);
//   - each placement's own sampling variance of its log std (from its recordings' spread) as the noise on it, so
//     a placement measured with scattered recordings pulls the field less;
//   - the log, so the field stays positive and its interval is a ratio.
// Away from the measurements the prediction returns to the fitted mean and its variance grows to s^2 plus the
// mean's own: the interval says how little is known there. A point outside the convex hull of the measured
// positions is marked as an extrapolation.
#include <array>
#include <string>
#include <vector>

#include "imutk/core/vocabulary.hpp"

namespace imutk::sim {

// One measured placement: where (cross-section plane, metres), its pooled std (deg) and the variance of the log of
// that std (from the spread of its recordings' stds: var(log std_j) / n).
struct FieldSample {
  std::string name;
  std::array<double, 2> position{};
  double std_deg = 0.0;
  double log_variance = 0.0;
};

struct FieldPrediction {
  double std_deg = 0.0;   // exp of the predicted log std (the median of the predictive distribution)
  double log_sd = 0.0;    // predictive sd of the log std
  Interval interval;      // of the std, deg, at the field's confidence
  bool extrapolated = false;  // outside the convex hull of the measured positions
};

class VibrationField {
 public:
  // Throws InputError for fewer than two samples, a non-positive std or non-finite values.
  VibrationField(std::vector<FieldSample> samples, double confidence = 0.95);

  [[nodiscard]] FieldPrediction at(const std::array<double, 2>& position) const;
  // The log of std(a) / std(b) under the joint posterior: value and 1-sigma (the two points' errors correlate).
  [[nodiscard]] Estimate log_ratio(const std::array<double, 2>& a, const std::array<double, 2>& b) const;

  [[nodiscard]] const std::vector<FieldSample>& samples() const noexcept { return samples_; }
  [[nodiscard]] double length_scale() const noexcept { return length_; }  // m
  [[nodiscard]] double signal_sd() const noexcept { return signal_sd_; }  // of the log std
  [[nodiscard]] double mean_std_deg() const noexcept;                     // exp of the fitted constant mean
  [[nodiscard]] double confidence() const noexcept { return confidence_; }
  // The convex hull of the measured positions, counter-clockwise (two points or one when they are collinear).
  [[nodiscard]] const std::vector<std::array<double, 2>>& hull() const noexcept { return hull_; }

 private:
  std::vector<FieldSample> samples_;
  double confidence_, z_;
  double length_ = 0.0, signal_sd_ = 0.0, mean_ = 0.0, mean_information_ = 0.0;
  std::vector<double> weights_;     // K^-1 (y - mean)
  std::vector<double> inverse_;     // K^-1, row-major
  std::vector<double> inverse_one_; // K^-1 1
  std::vector<std::array<double, 2>> hull_;
  [[nodiscard]] double kernel(const std::array<double, 2>& a, const std::array<double, 2>& b) const;
  [[nodiscard]] std::vector<double> cross(const std::array<double, 2>& p) const;
  [[nodiscard]] double covariance(const std::array<double, 2>& a, const std::array<double, 2>& b) const;
  [[nodiscard]] bool inside_hull(const std::array<double, 2>& p) const;
};

}  // namespace imutk::sim
