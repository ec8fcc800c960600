// The flight loop end to end on small rooms (simulated time drives it, so every figure here
// is deterministic): same seed same bytes, a wall known only once sensed forces a replan and a
// detour, a blinded sensor forces the safe stop, and every commit is stitched continuously.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "collision/fcl_checker.h"
#include "core/flatness.h"
#include "flight_fixture.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/fly_log.h"
#include "tests/factory/files.h"
#include "tests/factory/presets.h"

namespace morphplan {
namespace {

/** First colliding time of `trajectory` (from its time `from`) against `checker`, or -1. */
double firstCollision(const FclCollisionChecker& checker, const PiecewiseTrajectory& trajectory,
                      double from = 0.0) {
  for (double t = from; t <= trajectory.duration(); t += 0.005) {
    const Eigen::Vector4d s = trajectory.evaluate(t, 0);
    const BodyPose pose{s.head<3>(), s(3),
                        attitudeFromAcceleration(trajectory.evaluate(t, 2).head<3>(), 0.0)};
    if (checker.inCollision(pose)) return t;
  }
  return -1.0;
}

/** Largest jump of each derivative order (0..3 of p, 0..1 of r) over the log's commits. */
Eigen::Matrix<double, 6, 1> stitchJumps(const FlightLog& log) {
  Eigen::Matrix<double, 6, 1> worst = Eigen::Matrix<double, 6, 1>::Zero();
  for (std::size_t i = 1; i < log.committed.size(); ++i) {
    const CommittedTrajectory& a = log.committed[i - 1];
    const CommittedTrajectory& b = log.committed[i];
    const double u = b.timeS - a.timeS;
    const bool rest = u > a.trajectory.duration();  // past its end the old one holds at rest
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector4d before = rest && k > 0 ? Eigen::Vector4d::Zero() : a.trajectory.evaluate(u, k);
      const Eigen::Vector4d after = b.trajectory.evaluate(0.0, k);
      worst(k) = std::max(worst(k), (before.head<3>() - after.head<3>()).norm());
      if (k < 2) worst(4 + k) = std::max(worst(4 + k), std::abs(before(3) - after(3)));
    }
  }
  return worst;
}

struct Flight {
  FlightSummary summary;
  FlightLog log;
};

Flight fly(ScenePtr truth, const FlightOptions& options) {
  const PluginRegistry registry = makeBuiltinRegistry();
  Flight f;
  f.summary = runFlight(truth, test::testRobot(), test::flightPipeline(), registry, options, &f.log);
  return f;
}

TEST(FlightLoop, SameSeedWritesTheSameLogBytes) {
  FlightOptions options = test::flightOptions(test::sourcePath("configs/sensors/depth_camera.yaml"));
  options.maxFlightTimeS = 3.0;
  const Flight a = fly(test::flightRoom(true), options);
  const Flight b = fly(test::flightRoom(true), options);
  ASSERT_GT(a.log.rows.size(), 100u);
  ASSERT_GT(a.summary.replans, 3);
  EXPECT_EQ(flightLogCsv(a.log), flightLogCsv(b.log));
  EXPECT_EQ(committedCsv(a.log), committedCsv(b.log));
  EXPECT_EQ(mapRevealsCsv(a.log), mapRevealsCsv(b.log));
  EXPECT_FALSE(a.log.reveals.empty()) << "the camera should have seen the wall";
}

TEST(FlightLoop, WallKnownOnlyOnceSensedForcesAReplanAndAVerifiedDetour) {
  // The prior is the room without the wall; the truth has it.
  FlightOptions options = test::flightOptions(test::sourcePath("configs/sensors/depth_camera.yaml"));
  options.prior = FlightOptions::Prior::Full;
  options.priorScene = test::flightRoom(false);
  options.maxFlightTimeS = 60.0;  // the detour is slow: only reaching the goal counts here
  const ScenePtr truth = test::flightRoom(true);
  const Flight f = fly(truth, options);
  EXPECT_EQ(f.summary.status, "goal_reached") << f.summary.message;
  EXPECT_EQ(f.summary.collisions, 0);
  EXPECT_GE(f.summary.unsafeReplans, 1) << "the first plan crosses the wall: it must turn unsafe";
  // A detour: the flown path leaves the direct line round an end of the wall (|y| >= 1.2 + r).
  double maxAbsY = 0.0;
  for (const FlightLogRow& row : f.log.rows) maxAbsY = std::max(maxAbsY, std::abs(row.p.y()));
  EXPECT_GT(maxAbsY, 1.3);
  // The prior is wrong until the camera has seen the whole wall, so early commits may cross its
  // unseen parts; what must hold against the TRUTH (re-checked here with a separate FCL
  // checker): every flown pose, and the last plan, the one that reached the goal.
  BodyShape shape;
  shape.height = test::testRobot()->height();
  const FclCollisionChecker truthChecker(*truth, shape);
  ASSERT_FALSE(f.log.reveals.empty());
  for (const FlightLogRow& row : f.log.rows)
    ASSERT_FALSE(truthChecker.inCollision({row.p, row.r, row.q.toRotationMatrix()}))
        << "flown pose at " << row.t;
  const auto lastPlan = std::find_if(f.log.committed.rbegin(), f.log.committed.rend(),
                                     [](const CommittedTrajectory& c) { return c.kind == "plan"; });
  ASSERT_NE(lastPlan, f.log.committed.rend());
  EXPECT_LT(firstCollision(truthChecker, lastPlan->trajectory), 0.0)
      << "last plan, commit " << lastPlan->index;
  EXPECT_GT(f.summary.minTrueClearanceM, 0.0);
}

TEST(FlightLoop, BlindedSensorForcesTheSafeStopWhichEndsAtRest) {
  const std::string sensor =
      test::sensorFile("blind", [](YAML::Node& n) { n["faults"]["blind_from_s"] = 1.5; });
  FlightOptions options = test::flightOptions(sensor);
  options.stuckAfterS = 3.0;
  options.maxFlightTimeS = 10.0;
  const Flight f = fly(test::flightRoom(true), options);
  EXPECT_EQ(f.summary.collisions, 0);
  EXPECT_GE(f.summary.safeStops, 1);
  EXPECT_NE(f.summary.status, "goal_reached");
  EXPECT_NE(f.summary.status, "collision");
  // Once the map is older than the stale age (blind from 1.5 s, 0.5 s), every replan fails as
  // stale (from 2.0 s: the last good scan was at 1.467 s), no plan is committed after 2.1 s (a
  // replan at t commits at t + 0.1 s), and the robot ends
  // at rest on a stop.
  bool stale = false, planAfter = false;
  for (const FlightLogRow& row : f.log.rows) {
    if (row.events.find("replan_failed:stale_map") != std::string::npos) {
      stale = true;
      EXPECT_GT(row.t, 1.5 - 1.0 / 15.0 + 0.5);  // the last good scan plus the stale age
    }
    if (row.t > 2.1 + 1e-9 && row.events.find("commit") != std::string::npos) planAfter = true;
  }
  EXPECT_TRUE(stale);
  EXPECT_FALSE(planAfter);
  ASSERT_FALSE(f.log.rows.empty());
  EXPECT_LT(f.log.rows.back().v.norm(), 0.05);
  for (const CommittedTrajectory& c : f.log.committed)
    if (c.kind == "safe_stop") {
      EXPECT_LT(c.trajectory.evaluate(c.trajectory.duration(), 1).norm(), 1e-6) << "a stop must end at rest";
    }
}

TEST(FlightLoop, EveryCommitIsStitchedContinuously) {
  FlightOptions options = test::flightOptions(test::sourcePath("configs/sensors/depth_camera.yaml"));
  options.maxFlightTimeS = 6.0;
  const Flight f = fly(test::flightRoom(true), options);
  ASSERT_GT(f.log.committed.size(), 5u);
  const Eigen::Matrix<double, 6, 1> jumps = stitchJumps(f.log);
  EXPECT_LT(jumps(0), 1e-6) << "position";
  EXPECT_LT(jumps(1), 1e-6) << "velocity";
  EXPECT_LT(jumps(2), 1e-5) << "acceleration";
  EXPECT_LT(jumps(4), 1e-6) << "radius";
  EXPECT_LT(jumps(5), 1e-6) << "radius rate";
  EXPECT_NEAR(f.summary.maxStitchDiscontinuity, jumps.maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace morphplan
