// "Look where you go" (issue 16): the yaw schedule turns toward the velocity within its rate and
// acceleration bounds, starts from the state it replaces, scans when there is nothing to look
// at, gives the controllers body rates that match the attitude's finite differences, and in
// flight turns the camera toward a goal beside the start that it would never see at yaw 0.
#include <gtest/gtest.h>

#include <cmath>

#include "core/flatness.h"
#include "flight_fixture.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/fly_log.h"
#include "pipeline/heading.h"
#include "plugins/controllers/flat_reference.h"
#include "tests/factory/files.h"
#include "tests/factory/presets.h"

namespace morphplan {
namespace {

/** A one-piece trajectory p(t) = p0 + v t + c t^2 (radius 0.2) over [0, T]. */
PiecewiseTrajectory line(const Eigen::Vector3d& p0, const Eigen::Vector3d& v, double T,
                         const Eigen::Vector3d& c = Eigen::Vector3d::Zero()) {
  TrajectoryPiece piece;
  piece.duration = T;
  piece.coefficients.row(0) << p0.x(), p0.y(), p0.z(), 0.2;
  piece.coefficients.row(1) << v.x(), v.y(), v.z(), 0.0;
  piece.coefficients.row(2) << c.x(), c.y(), c.z(), 0.0;
  return PiecewiseTrajectory({piece});
}

/** Heading of an attitude: the direction of body +x in the horizontal plane. */
double headingOf(const Eigen::Matrix3d& R) {
  return std::atan2(R(1, 0), R(0, 0));
}

TEST(Heading, TurnsTowardTheVelocityWithinTheRateAndAccelerationBounds) {
  const HeadingOptions o;
  const PiecewiseTrajectory t = line({0, 0, 1}, {0, 1, 0}, 6.0);  // along +y at 1 m/s
  const YawProfile p = planHeading(t, {0.0, 0.0, 0.0}, 0.0, std::nullopt, o);
  EXPECT_LE(p.maxRate(), o.maxRate + 1e-9);
  EXPECT_LE(p.maxAcceleration(), o.maxAcceleration + 1e-9);
  double overshoot = 0.0;
  for (double u = 0.0; u <= 6.0; u += 0.01) {
    const double e = wrapAngle(p.at(u).yaw - M_PI / 2);
    overshoot = std::max(overshoot, e);
    if (u >= 3.0) {
      EXPECT_LT(std::abs(e), 0.02) << "at " << u;
    }
  }
  EXPECT_LT(overshoot, 0.02);
  EXPECT_EQ(p.at(p.endTime() + 1.0).rate, 0.0) << "it ends at rest";
  // Without the schedule's turn the camera would still look along x: the yaw really moved.
  EXPECT_GT(p.at(1.0).yaw, 0.3);
}

TEST(Heading, StartsFromTheYawAndRateItReplaces) {
  const HeadingOptions o;
  const PiecewiseTrajectory t = line({0, 0, 1}, {-1, 0, 0}, 4.0);
  const YawProfile p = planHeading(t, {0.7, -0.8, 0.0}, 0.3, std::nullopt, o);
  EXPECT_DOUBLE_EQ(p.at(0.3).yaw, 0.7);
  EXPECT_DOUBLE_EQ(p.at(0.3).rate, -0.8);
  EXPECT_NEAR(p.at(0.3 + 1e-6).yaw, 0.7, 1e-6);
  EXPECT_NEAR(p.at(0.3 + 1e-6).rate, -0.8, 1e-5);
  // A start above the rate bound is brought down at the acceleration bound, not in a jump.
  const YawProfile fast = planHeading(t, {0.0, 3.0, 0.0}, 0.0, std::nullopt, o);
  EXPECT_NEAR(fast.at(0.0).rate, 3.0, 1e-12);
  EXPECT_LE(fast.maxAcceleration(), o.maxAcceleration + 1e-9);
  EXPECT_LE(std::abs(fast.at(1.0 + o.stepS).rate), o.maxRate + 1e-9);
}

TEST(Heading, LooksAtTheLookAheadPointWhenSlowAndScansWithNothingToLookAt) {
  const HeadingOptions o;
  const PiecewiseTrajectory rest = line({1, 1, 1}, {0, 0, 0}, 1.0);
  const YawProfile look = planHeading(rest, {0.0, 0.0, 0.0}, 0.0, Eigen::Vector3d(1, 3, 1), o);
  EXPECT_NEAR(wrapAngle(look.at(3.0).yaw - M_PI / 2), 0.0, 0.02);
  // Straight above: no horizontal direction, so it sweeps at the scan rate.
  const YawProfile scan = planHeading(rest, {0.0, 0.0, 0.0}, 0.0, Eigen::Vector3d(1, 1, 3), o);
  EXPECT_GT(scan.at(1.0 + o.tailS).yaw, 0.8 * o.scanRate * (1.0 + o.tailS - 0.5));
  EXPECT_NEAR(scan.at(2.0).rate, o.scanRate, 1e-9);
}

TEST(Heading, FlatReferenceBodyRatesMatchTheAttitudesFiniteDifferences) {
  const PiecewiseTrajectory t = line({0, 0, 1}, {0.5, 0.2, 0.1}, 3.0, {0.3, -0.4, 0.2});
  const YawProfile yaw = planHeading(t, {0.4, 0.5, 0.0}, 0.0, Eigen::Vector3d(0, 4, 1));
  const FlatReference ref(t, yaw);
  ASSERT_GT(yaw.maxRate(), 0.3);
  const double h = 1e-5;
  for (double u : {0.05, 0.5, 1.1, 2.0, 2.9, 3.5, 4.2}) {  // the last two after the end: at rest, turning
    const Eigen::Matrix3d dR = (ref.at(u + h).R - ref.at(u - h).R) / (2 * h);
    const Eigen::Matrix3d W = ref.at(u).R.transpose() * dR;
    const Eigen::Vector3d omega(W(2, 1), W(0, 2), W(1, 0));
    EXPECT_LT((ref.at(u).omega - omega).norm(), 1e-4) << "at " << u;
    EXPECT_NEAR(wrapAngle(headingOf(ref.at(u).R) - yaw.at(u).yaw), 0.0, 0.05) << "at " << u;
  }
}

TEST(Heading, OnlyAYawSymmetricBodyTurns) {
  EXPECT_TRUE(yawSymmetricBody(std::nullopt));
  Payload box;  // 0.2 x 0.2 x 0.4 box: its corners move with the yaw
  EXPECT_FALSE(yawSymmetricBody(box));
  Payload cylinder;
  cylinder.shape = Payload::Shape::Cylinder;
  EXPECT_TRUE(yawSymmetricBody(cylinder));
  cylinder.offset.x() = 0.02;
  EXPECT_FALSE(yawSymmetricBody(cylinder));
}

struct Flight {
  FlightSummary summary;
  FlightLog log;
};

/** The room without its wall, with the goal 2.8 m to the left of the start: at yaw 0 the
 *  camera (87 deg across, looking along +x) never sees the way there. */
Flight flySideways(bool heading, const std::string& controller, double maxTime) {
  auto room = std::const_pointer_cast<Scene>(test::flightRoom(false));
  room->start = EndpointState{Eigen::Vector3d(1.0, -1.4, 1.0), std::nullopt};
  room->goal = EndpointState{Eigen::Vector3d(1.0, 1.4, 1.0), std::nullopt};
  FlightOptions options = test::flightOptions(test::sourcePath("configs/sensors/depth_camera.yaml"));
  options.lookWhereYouGo = heading;
  options.controllerType = controller;
  options.maxFlightTimeS = maxTime;
  const PluginRegistry registry = makeBuiltinRegistry();
  Flight f;
  f.summary = runFlight(room, test::testRobot(), test::flightPipeline(), registry, options, &f.log);
  return f;
}

/** Largest |actual heading - reference yaw| over the rows. */
double worstYawError(const FlightLog& log) {
  double worst = 0.0;
  for (const FlightLogRow& row : log.rows)
    worst = std::max(worst, std::abs(wrapAngle(headingOf(row.q.toRotationMatrix()) - row.yawRef)));
  return worst;
}

TEST(FlightHeading, TurningRevealsTheWayToAGoalBesideTheStart) {
  const Flight with = flySideways(true, "geometric", 20.0);
  EXPECT_EQ(with.summary.status, "goal_reached") << with.summary.message;
  EXPECT_EQ(with.summary.collisions, 0);
  const Flight without = flySideways(false, "geometric", 20.0);
  EXPECT_NE(without.summary.status, "goal_reached") << "at yaw 0 the way should stay unseen";
  EXPECT_EQ(without.summary.collisions, 0);
  EXPECT_LT(without.summary.knownFraction, with.summary.knownFraction);
  for (const FlightLogRow& row : without.log.rows) ASSERT_EQ(row.yawRef, 0.0);
  EXPECT_LT(worstYawError(with.log), 0.15);
}

TEST(FlightHeading, EveryHeadingSwitchIsContinuousInYawAndRate) {
  const Flight f = flySideways(true, "geometric", 8.0);
  ASSERT_GT(f.log.headings.size(), 5u);
  for (std::size_t i = 1; i < f.log.headings.size(); ++i) {
    const HeadingChange& a = f.log.headings[i - 1];
    const HeadingChange& b = f.log.headings[i];
    const YawState before = a.yaw.at(b.timeS - a.clockOffsetS), after = b.yaw.at(b.timeS - b.clockOffsetS);
    EXPECT_NEAR(before.yaw, after.yaw, 1e-9) << "switch " << i;
    EXPECT_NEAR(before.rate, after.rate, 1e-9) << "switch " << i;
    EXPECT_LE(b.yaw.maxRate(), HeadingOptions{}.maxRate + 1e-9);
    EXPECT_LE(b.yaw.maxAcceleration(), HeadingOptions{}.maxAcceleration + 1e-9);
  }
}

TEST(FlightHeading, EveryControllerTracksTheHeading) {
  for (const char* controller : {"nmpc", "nmpc_enhanced"}) {
    const Flight f = flySideways(true, controller, 5.0);
    EXPECT_EQ(f.summary.collisions, 0) << controller;
    double turned = 0.0;
    for (const FlightLogRow& row : f.log.rows) turned = std::max(turned, std::abs(row.yawRef));
    EXPECT_GT(turned, 1.0) << controller << ": the reference should have turned toward the goal";
    EXPECT_LT(worstYawError(f.log), 0.15) << controller;
  }
}

}  // namespace
}  // namespace morphplan
