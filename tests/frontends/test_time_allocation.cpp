// Trapezoidal time allocation of geometric paths.
#include <gtest/gtest.h>

#include "plugins/frontends/time_allocation.h"

namespace morphplan {
namespace {

TEST(TimeAllocation, TrapezoidByHand) {
  // v = 2, a = 3: accelerating to 2 m/s takes 2/3 s and 2/3 m; 5 m -> 4/3 s + (5 - 4/3)/2 s.
  EXPECT_NEAR(trapezoidalDuration(5.0, 2.0, 3.0), 4.0 / 3.0 + (5.0 - 4.0 / 3.0) / 2.0, 1e-12);
  // Triangular: 0.5 m -> 2 sqrt(0.5 / 3).
  EXPECT_NEAR(trapezoidalDuration(0.5, 2.0, 3.0), 2.0 * std::sqrt(0.5 / 3.0), 1e-12);
  EXPECT_NEAR(trapezoidalProgress(trapezoidalDuration(5.0, 2.0, 3.0) / 2, 5.0, 2.0, 3.0), 2.5, 1e-12);
  EXPECT_DOUBLE_EQ(trapezoidalProgress(100.0, 5.0, 2.0, 3.0), 5.0);
}

TEST(TimeAllocation, RadiusLimitsCanDominate) {
  DynamicLimits L;
  // 0.05 m of travel but 0.08 m of shrink at 0.3 m/s, 1 m/s^2.
  const std::vector<Eigen::Vector4d> v = {Eigen::Vector4d(0, 0, 1, 0.211),
                                          Eigen::Vector4d(0.05, 0, 1, 0.131)};
  const auto w = allocateTimes(v, L);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NEAR(w.back().t, trapezoidalDuration(0.08, 0.3, 1.0), 1e-9);
}

TEST(TimeAllocation, SubdividesLongSegmentsOnTheLine) {
  DynamicLimits L;
  const std::vector<Eigen::Vector4d> v = {Eigen::Vector4d(0, 0, 1, 0.2), Eigen::Vector4d(4, 0, 1, 0.2),
                                          Eigen::Vector4d(4, 3, 1, 0.2)};
  const auto w = allocateTimes(v, L, 1.0);
  ASSERT_EQ(w.size(), 8u);  // 4 + 3 pieces + start
  for (std::size_t i = 1; i < w.size(); ++i) {
    EXPECT_GT(w[i].t, w[i - 1].t);
    EXPECT_LE((w[i].p - w[i - 1].p).norm(), 1.0 + 1e-9);
    EXPECT_FALSE(w[i].hasVelocity);
  }
  EXPECT_NEAR(w[4].t, trapezoidalDuration(4.0, 2.0, 3.0), 1e-9);
  EXPECT_NEAR(w[2].t, 0.5 * w[4].t, 1e-6);  // the middle of a symmetric profile
  EXPECT_NEAR(polylineLength(w), 7.0, 1e-9);
}

}  // namespace
}  // namespace morphplan
