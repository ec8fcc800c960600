// Thrust allocation under saturation (issue 16): the wrenches the geometric controller asked
// for while it lost its attitude in the seed-2 max_size flight with the heading schedule on
// (narrow_gaps, 7.85 and 7.95 s). A per-rotor clamp of H^-1 w left the roll and pitch moments
// far from (even opposed to) the demand; the allocation must keep the collective thrust and
// the roll/pitch direction and give up yaw first. Oracle: the wrench H t of the thrusts.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "core/robot_model.h"
#include "plugins/controllers/thrust_allocation.h"

using namespace morphplan;

namespace {

void checkAllocation(const Eigen::Vector4d& w) {
  const RobotModelPtr robot = RobotModel::loadDefault();
  const double r = 0.211, lo = robot->actuators().minRotorThrust, hi = robot->actuators().maxRotorThrust;
  const Eigen::Matrix4d H = robot->allocation(r, robot->massProperties(r).com);
  // The demand is infeasible (else there is nothing to test).
  const Eigen::Vector4d naive = H.inverse() * w;
  ASSERT_TRUE((naive.array() < lo).any() || (naive.array() > hi).any());

  const Eigen::Vector4d t = allocateThrusts(H, w, lo, hi);
  EXPECT_TRUE((t.array() >= lo).all() && (t.array() <= hi).all());
  const Eigen::Vector4d out = H * t;
  EXPECT_NEAR(out(0), w(0), 1e-9) << "collective thrust kept";
  const Eigen::Vector2d asked = w.segment<2>(1), got = out.segment<2>(1);
  // Roll/pitch: same direction, scaled by s in (0, 1]; a full roll/pitch moment when yaw yields.
  const double s = got.dot(asked) / asked.squaredNorm();
  EXPECT_GT(s, 0.0);
  EXPECT_LE(s, 1.0 + 1e-9);
  EXPECT_NEAR((got - s * asked).norm(), 0.0, 1e-9) << "roll/pitch direction kept";
  // Yaw: the same sign, no larger, and zero unless roll/pitch are met in full.
  EXPECT_GE(out(3) * w(3), -1e-12);
  EXPECT_LE(std::abs(out(3)), std::abs(w(3)) + 1e-9);
  if (s < 1.0 - 1e-9) {
    EXPECT_NEAR(out(3), 0.0, 1e-9);
  }
  // The per-rotor clamp this replaces delivered much less of the roll/pitch demand.
  Eigen::Vector4d clamped = naive;
  for (int i = 0; i < 4; ++i) clamped(i) = std::clamp(clamped(i), lo, hi);
  const Eigen::Vector2d clampedRp = (H * clamped).segment<2>(1);
  EXPECT_LT((got - asked).norm() + 0.2 * asked.norm(), (clampedRp - asked).norm())
      << "new " << got.transpose() << " clamp " << clampedRp.transpose() << " asked " << asked.transpose();
}

}  // namespace

TEST(ThrustAllocation, BrakingWithTurningHeadingYawYieldsFirst) {
  // 7.85 s: f 15.737 N, M (-0.452, -0.920, 0.174) N m (clamped: rotors 3 and 4 at the limits).
  checkAllocation(Eigen::Vector4d(15.737, -0.4515, -0.9201, 0.1743));
}

TEST(ThrustAllocation, RollPitchBeyondReachKeepsDirection) {
  // 7.95 s: f 16.306 N, M (1.306, 1.862, -0.645) N m: the yaw demand alone is ~3x the drag
  // torque available; the clamp pinned rotors 2 and 4 high, 1 and 3 low (a yaw torque only).
  checkAllocation(Eigen::Vector4d(16.306, 1.3058, 1.8616, -0.6451));
}

TEST(ThrustAllocation, FeasibleDemandIsExact) {
  const RobotModelPtr robot = RobotModel::loadDefault();
  const double r = 0.211, lo = robot->actuators().minRotorThrust, hi = robot->actuators().maxRotorThrust;
  const Eigen::Matrix4d H = robot->allocation(r, robot->massProperties(r).com);
  const Eigen::Vector4d w(15.7, 0.05, -0.08, 0.01);
  const Eigen::Vector4d out = H * allocateThrusts(H, w, lo, hi);
  EXPECT_NEAR((out - w).norm(), 0.0, 1e-9);
}
