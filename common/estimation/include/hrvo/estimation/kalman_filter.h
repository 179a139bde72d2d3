// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>

#include "hrvo/base/time.h"

namespace hrvo::estimation {

/// Noise model of the constant-velocity filter.
struct KalmanParams {
  /// [m^2/s^3] spectral density of the white-noise acceleration (per axis).
  double accel_noise_density = 2e-3;
  /// [m] std-dev of one position measurement (per axis).
  double position_sigma = 0.002;
  /// [m] and [m/s] initial std-devs when a track starts from its first measurement.
  double initial_position_sigma = 0.01;
  double initial_velocity_sigma = 0.5;
};

/// Constant-velocity Kalman filter on the state (x, y, vx, vy) in the floor frame, with a
/// white-noise acceleration process model and position measurements.
/// The covariance is kept symmetric positive definite (Joseph-form update).
class ConstantVelocityKalmanFilter {
 public:
  using State = Eigen::Matrix<double, 4, 1>;
  using Covariance = Eigen::Matrix<double, 4, 4>;

  explicit ConstantVelocityKalmanFilter(const KalmanParams& params = {});

  /// Starts the track at measured position p_W [m] at time t; velocity 0.
  void initialize(const Eigen::Vector2d& p_W, WallTime t);
  [[nodiscard]] bool initialized() const { return initialized_; }

  /// Predicts the state to time t. t earlier than the filter's time is ignored (returns false).
  bool predict(WallTime t);
  /// Predicts to t, then fuses the position measurement p_W [m]. Returns false (and changes
  /// nothing) if p_W is not finite or t is earlier than the filter's time.
  bool update(const Eigen::Vector2d& p_W, WallTime t);

  [[nodiscard]] WallTime time() const { return time_; }
  [[nodiscard]] const State& state() const { return x_; }
  [[nodiscard]] const Covariance& covariance() const { return P_; }
  [[nodiscard]] Eigen::Vector2d position() const { return x_.head<2>(); }
  [[nodiscard]] Eigen::Vector2d velocity() const { return x_.tail<2>(); }
  /// [m] sqrt of the larger eigenvalue of the position covariance.
  [[nodiscard]] double positionSigma() const { return positionSigmaOf(P_); }
  /// [m/s] sqrt of the larger eigenvalue of the velocity covariance.
  [[nodiscard]] double velocitySigma() const { return velocitySigmaOf(P_); }
  /// The same for any covariance of this state (an extrapolated one, say).
  static double positionSigmaOf(const Covariance& P);
  static double velocitySigmaOf(const Covariance& P);

  /// State and covariance extrapolated to time t without changing the filter.
  void extrapolate(WallTime t, State& x, Covariance& P) const;

 private:
  KalmanParams params_;
  bool initialized_ = false;
  WallTime time_;
  State x_ = State::Zero();
  Covariance P_ = Covariance::Identity();
};

}  // namespace hrvo::estimation
