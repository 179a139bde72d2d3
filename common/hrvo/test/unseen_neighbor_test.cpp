#include "hrvo/hrvo/unseen_neighbor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace hrvo {
namespace {

DiscState movingDisc() {
  DiscState disc;
  disc.p_W = {2.0, 0.0};
  disc.v_W = {0.3, 0.4};  // |v| = 0.5 m/s
  disc.radius = 0.17;
  disc.position_sigma = 0.001;
  disc.velocity_sigma = 0.01;
  return disc;
}

TEST(WidenUnseen, MeasuredNowIsUnchanged) {
  const DiscState widened = widenUnseen(movingDisc(), 0.0, 0.5);
  EXPECT_EQ(widened.radius, 0.17);
  EXPECT_EQ(widened.p_W, movingDisc().p_W);
  EXPECT_EQ(widened.position_sigma, 0.001);
}

TEST(WidenUnseen, RadiusGrowsByMaxSpeedPlusOwnSpeedTimesAge) {
  // 2 s unseen at max speed 0.5 m/s and |v| = 0.5 m/s: reach (0.5 + 0.5) * 2 = 2 m.
  const DiscState widened = widenUnseen(movingDisc(), 2.0, 0.5);
  EXPECT_DOUBLE_EQ(widened.radius, 0.17 + 2.0);
  EXPECT_EQ(widened.p_W, movingDisc().p_W);
  EXPECT_EQ(widened.v_W, movingDisc().v_W);
  EXPECT_EQ(widened.velocity_sigma, 0.01);
}

TEST(WidenUnseen, EveryReachablePositionStaysInside) {
  // Last measured at p0 with v; the prediction is p0 + v * age. Any path at <= max_speed ends
  // within max_speed * age of p0: check the farthest points in 16 directions.
  const double age = 1.5;
  const double max_speed = 0.5;
  DiscState predicted = movingDisc();
  const Vector2 p0 = predicted.p_W - age * predicted.v_W;
  const DiscState widened = widenUnseen(predicted, age, max_speed);
  for (int k = 0; k < 16; ++k) {
    const double angle = k * 2.0 * M_PI / 16.0;
    const Vector2 reached = p0 + max_speed * age * Vector2(std::cos(angle), std::sin(angle));
    EXPECT_LE((reached - widened.p_W).norm() + predicted.radius, widened.radius + 1e-12) << k;
  }
}

TEST(WidenUnseen, BadAgesLeaveTheDiscAlone) {
  EXPECT_EQ(widenUnseen(movingDisc(), -1.0, 0.5).radius, 0.17);
  EXPECT_EQ(widenUnseen(movingDisc(), std::numeric_limits<double>::quiet_NaN(), 0.5).radius, 0.17);
  EXPECT_EQ(widenUnseen(movingDisc(), std::numeric_limits<double>::infinity(), 0.5).radius, 0.17);
}

}  // namespace
}  // namespace hrvo
