// SPDX-License-Identifier: Apache-2.0
#include "hrvo/estimation/kalman_filter.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <random>

namespace hrvo::estimation {
namespace {

void expectSymmetricPositiveDefinite(const ConstantVelocityKalmanFilter::Covariance& P) {
  EXPECT_LT((P - P.transpose()).cwiseAbs().maxCoeff(), 1e-15);
  const Eigen::SelfAdjointEigenSolver<ConstantVelocityKalmanFilter::Covariance> solver(P);
  EXPECT_GT(solver.eigenvalues().minCoeff(), 0.0) << P;
}

// A robot at 0.25 m/s along a diagonal, measured at 15 Hz with 2 mm noise. After settling, the
// RMS velocity error is under 20 mm/s and the covariance is consistent with the actual error: the
// mean normalised estimation error squared of the 4-d state is near 4 (chi-square mean).
TEST(KalmanFilter, ConstantVelocityTrackConvergesWithConsistentCovariance) {
  KalmanParams params;
  params.position_sigma = 0.002;
  params.accel_noise_density = 2e-3;
  ConstantVelocityKalmanFilter filter(params);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, params.position_sigma);
  const Eigen::Vector2d velocity(0.25 / std::sqrt(2.0), 0.25 / std::sqrt(2.0));
  const double dt = 1.0 / 15.0;
  double velocity_error_sq = 0.0, nees = 0.0;
  int settled = 0;
  for (int k = 0; k < 600; ++k) {
    const double t = k * dt;
    const Eigen::Vector2d truth = Eigen::Vector2d(-1.0, 0.5) + velocity * t;
    ASSERT_TRUE(filter.update(truth + Eigen::Vector2d(noise(rng), noise(rng)), wallTimeAt(t)));
    expectSymmetricPositiveDefinite(filter.covariance());
    if (k < 30) continue;
    ConstantVelocityKalmanFilter::State error;
    error << filter.position() - truth, filter.velocity() - velocity;
    velocity_error_sq += error.tail<2>().squaredNorm();
    nees += error.dot(filter.covariance().inverse() * error);
    ++settled;
  }
  EXPECT_LT(std::sqrt(velocity_error_sq / settled), 0.02);
  EXPECT_GT(nees / settled, 1.0);
  EXPECT_LT(nees / settled, 8.0);
}

TEST(KalmanFilter, PredictionGrowsUncertaintyAndMovesTheMean) {
  ConstantVelocityKalmanFilter filter;
  filter.update({0.0, 0.0}, wallTimeAt(0.0));
  filter.update({0.025, 0.0}, wallTimeAt(0.1));
  filter.update({0.05, 0.0}, wallTimeAt(0.2));
  const double sigma_before = filter.positionSigma();
  ConstantVelocityKalmanFilter::State x;
  ConstantVelocityKalmanFilter::Covariance P;
  filter.extrapolate(wallTimeAt(1.2), x, P);
  EXPECT_GT(ConstantVelocityKalmanFilter::positionSigmaOf(P), sigma_before);
  EXPECT_GT(x(0), filter.position().x());
  expectSymmetricPositiveDefinite(P);
  EXPECT_EQ(filter.time(), wallTimeAt(0.2));  // extrapolate does not change the filter
}

TEST(KalmanFilter, RejectsNonFiniteAndPastMeasurements) {
  ConstantVelocityKalmanFilter filter;
  EXPECT_FALSE(filter.update({NAN, 0.0}, wallTimeAt(0.0)));
  EXPECT_FALSE(filter.initialized());
  EXPECT_TRUE(filter.update({1.0, 1.0}, wallTimeAt(1.0)));
  EXPECT_FALSE(filter.update({1.0, 1.0}, wallTimeAt(0.5)));
  EXPECT_FALSE(filter.update({1.0, INFINITY}, wallTimeAt(2.0)));
  EXPECT_FALSE(filter.predict(wallTimeAt(0.5)));
  EXPECT_EQ(filter.time(), wallTimeAt(1.0));
  EXPECT_TRUE(filter.state().allFinite());
}

}  // namespace
}  // namespace hrvo::estimation
