#pragma once
// Simulated IMU at its own sample rate. Gyro (deg/s) = true rate + turn-on bias + bias instability (a first-order
// Gauss-Markov process matched to the Allan floor of B) + rate random walk (K) + white noise (N), quantised at the
// LSB; IEEE Std 952-1997 Annex C for the meaning of N, B, K. Accelerometer angle (deg) = true angle + white noise
// at the placement's measured standard deviation + an optional term proportional to the wheel's acceleration.
#include <cstdint>
#include <optional>
#include <random>

#include "imutk/noise/model.hpp"
#include "imutk/sim/lever_arm.hpp"

namespace imutk::sim {

struct GyroNoise {
  double white_density = 0.00905;     // N, deg/sqrt(s) (thesis Table 3.1, "angle random walk")
  double bias_instability = 0.00395;  // B, deg/s (Table 3.1)
  double bias_correlation_time = 0.0; // s, of the Gauss-Markov stand-in for B; <= 0: where N meets the B floor
  double rate_random_walk = 0.014;    // K, deg/s/sqrt(s) (Table 3.1 "velocity random walk" read as K)
  double turn_on_bias = 0.24;         // deg/s (Gyroreadings.mat: -27.6 counts x 8.75 m deg/s, magnitude)
  double lsb = 1.0 / 131.0;           // deg/s per count (MPU-6050 at +-250 deg/s); 0: no quantisation
};

struct AccelNoise {
  double angle_std = 0.42;              // deg per sample (placement's pooled std; default Table 4.1, E)
  double wheel_acceleration_coupling = 0.0;  // deg per rad/s^2 of wheel acceleration (vibration); 0: none
};

struct SensorNoise {
  GyroNoise gyro;
  AccelNoise accel;
  double rate_hz = 1000.0;  // IMU sample rate (firmware: 1 kHz sample-rate register)
  // Where the IMU sits (lever_arm.hpp): its accelerometer then reads the specific force there, not the true tilt.
  // Absent: no kinematics, the accelerometer angle is the true tilt plus noise (as before positions were modelled).
  std::optional<LeverArm> position;
};

// N, B, K of a noise fit (the allan-variance JSON as read by noise::read_fit_file) in deg/s units;
// absent terms become 0. Throws InputError for a non-rate unit or a fit without N.
GyroNoise gyro_noise_from_fit(const noise::NoiseModel& fit, GyroNoise base = {});

// The steady-state standard deviation of the Gauss-Markov process whose Allan-deviation peak equals the
// flicker floor sqrt(2 ln 2 / pi) B of a bias instability B.
double gauss_markov_sigma_for_bias_instability(double bias_instability);

struct ImuSample {
  double gyro_rate_dps = 0.0;
  double accel_angle_deg = 0.0;
};

class ImuSimulator {
 public:
  ImuSimulator(const SensorNoise& noise, std::uint64_t seed);
  // One sample of the true body angle (rad), rate (rad/s) and wheel acceleration (rad/s^2); advances the
  // bias processes by one sample period.
  ImuSample sample(double angle, double rate, double wheel_acceleration);

 private:
  SensorNoise noise_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double dt_;
  double white_std_, walk_std_, gm_decay_, gm_drive_std_;
  double walk_ = 0.0, gauss_markov_ = 0.0, turn_on_ = 0.0;
};

}  // namespace imutk::sim
