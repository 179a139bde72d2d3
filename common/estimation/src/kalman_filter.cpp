// SPDX-License-Identifier: Apache-2.0
#include "hrvo/estimation/kalman_filter.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace hrvo::estimation {
namespace {

using Matrix24 = Eigen::Matrix<double, 2, 4>;

// Constant-velocity transition and white-noise-acceleration covariance over dt, per axis pair
// (x, vx) and (y, vy): Q = q [[dt^3/3, dt^2/2], [dt^2/2, dt]].
void propagate(double dt, double q, ConstantVelocityKalmanFilter::State& x,
               ConstantVelocityKalmanFilter::Covariance& P) {
  ConstantVelocityKalmanFilter::Covariance F = ConstantVelocityKalmanFilter::Covariance::Identity();
  F(0, 2) = dt;
  F(1, 3) = dt;
  ConstantVelocityKalmanFilter::Covariance Q = ConstantVelocityKalmanFilter::Covariance::Zero();
  const double dt2 = dt * dt;
  for (int axis = 0; axis < 2; ++axis) {
    Q(axis, axis) = q * dt2 * dt / 3.0;
    Q(axis, axis + 2) = q * dt2 / 2.0;
    Q(axis + 2, axis) = q * dt2 / 2.0;
    Q(axis + 2, axis + 2) = q * dt;
  }
  x = F * x;
  P = F * P * F.transpose() + Q;
  P = 0.5 * (P + P.transpose());
}

double largestEigenSqrt(const Eigen::Matrix2d& block) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(block, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(0.0, solver.eigenvalues().maxCoeff()));
}

}  // namespace

ConstantVelocityKalmanFilter::ConstantVelocityKalmanFilter(const KalmanParams& params)
    : params_(params) {}

void ConstantVelocityKalmanFilter::initialize(const Eigen::Vector2d& p_W, WallTime t) {
  x_ << p_W, 0.0, 0.0;
  P_.setZero();
  const double ps = params_.initial_position_sigma;
  const double vs = params_.initial_velocity_sigma;
  P_.diagonal() << ps * ps, ps * ps, vs * vs, vs * vs;
  time_ = t;
  initialized_ = true;
}

bool ConstantVelocityKalmanFilter::predict(WallTime t) {
  if (!initialized_ || t < time_) return false;
  propagate(seconds(t - time_), params_.accel_noise_density, x_, P_);
  time_ = t;
  return true;
}

bool ConstantVelocityKalmanFilter::update(const Eigen::Vector2d& p_W, WallTime t) {
  if (!p_W.allFinite()) return false;
  if (!initialized_) {
    initialize(p_W, t);
    return true;
  }
  if (t < time_) return false;
  predict(t);
  Matrix24 H = Matrix24::Zero();
  H(0, 0) = 1.0;
  H(1, 1) = 1.0;
  const double r = params_.position_sigma * params_.position_sigma;
  const Eigen::Matrix2d R = r * Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d S = H * P_ * H.transpose() + R;
  const Eigen::Matrix<double, 4, 2> K = P_ * H.transpose() * S.inverse();
  x_ += K * (p_W - H * x_);
  // Joseph form keeps P symmetric positive definite under rounding.
  const Covariance I_KH = Covariance::Identity() - K * H;
  P_ = I_KH * P_ * I_KH.transpose() + K * R * K.transpose();
  P_ = 0.5 * (P_ + P_.transpose());
  return true;
}

double ConstantVelocityKalmanFilter::positionSigmaOf(const Covariance& P) {
  return largestEigenSqrt(P.topLeftCorner<2, 2>());
}

double ConstantVelocityKalmanFilter::velocitySigmaOf(const Covariance& P) {
  return largestEigenSqrt(P.bottomRightCorner<2, 2>());
}

void ConstantVelocityKalmanFilter::extrapolate(WallTime t, State& x, Covariance& P) const {
  x = x_;
  P = P_;
  if (initialized_ && t > time_) {
    propagate(seconds(t - time_), params_.accel_noise_density, x, P);
  }
}

}  // namespace hrvo::estimation
