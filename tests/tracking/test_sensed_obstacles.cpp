// The flight loop's moving-obstacle side (pipeline/sensed_obstacles.h): the sensor sees the
// moving shapes through it, its predictions carry the tracked constant velocity within the
// filter's own uncertainty, the known map gets no ghost wall from a passing obstacle, the
// truth check sees the true shapes at the given time, and bad settings are input errors.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "collision/known_map.h"
#include "core/errors.h"
#include "pipeline/sensed_obstacles.h"
#include "tests/tracking/tracking_test_util.h"

namespace morphplan {
namespace {

using test::movingSphere;
using test::shippedCamera;

BodyShape body() {
  BodyShape b;
  b.height = 0.1;
  return b;
}

/** A level camera at (0, 0, 1) looking along +x over an empty octree, its moving geometry
 *  attached by `sensed`. */
RangeSensor sensorFor(const SensedObstacles& sensed, std::uint64_t seed) {
  RangeSensor sensor(shippedCamera(), std::make_shared<const octomap::OcTree>(0.1), seed);
  sensed.attach(sensor);
  return sensor;
}

RangeScan scanAt(const RangeSensor& sensor, double t) {
  return sensor.scan(Eigen::Vector3d(0.0, 0.0, 1.0), Eigen::Quaterniond::Identity(), t);
}

TEST(SensedObstacles, PredictionCarriesTheTrueVelocityWithinTheFilterUncertainty) {
  const Eigen::Vector3d v(-0.2, 0.9, 0.0);
  const DynamicObstacle truth = movingSphere(Eigen::Vector3d(4.0, -1.2, 1.0), v, 0.35);
  SensedObstacleOptions options;
  SensedObstacles sensed({truth}, body(), options, true);
  ASSERT_TRUE(sensed.sensed());
  const RangeSensor sensor = sensorFor(sensed, 3);
  const double period = sensor.periodS();
  for (int k = 0; k * period <= 2.0; ++k) sensed.onScan(scanAt(sensor, k * period), k * period);
  ASSERT_EQ(sensed.tracker().tracks().size(), 1u);
  const ConstantVelocityFilter& f = sensed.tracker().tracks().front().filter;
  // The velocity's standard deviation along its worst direction, from the filter's covariance.
  const Eigen::Matrix3d Pv = f.covariance().bottomRightCorner<3, 3>();
  const double sigmaV =
      std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(Pv).eigenvalues().maxCoeff());
  const std::vector<DynamicObstacle> plan =
      sensed.forPlanning(f.timeS(), Eigen::Vector3d(0.0, 0.0, 1.0), 0.2, 0.05);
  ASSERT_EQ(plan.size(), 1u);
  EXPECT_EQ(plan.front().motion.kind, ObstacleMotion::Kind::ConstantVelocity);
  EXPECT_LT((plan.front().motion.velocity - v).norm(), 4.0 * sigmaV) << "sigma_v " << sigmaV;
  // The prediction's centre at the horizon is the filter's extrapolation, and its inflation
  // grows with the prediction time at least at the configured rate.
  const double h = options.predictionHorizonS;
  EXPECT_LT((plan.front().centreAt(f.timeS() + h) - (f.position() + h * f.velocity())).norm(), 1e-9);
  EXPECT_GE(plan.front().radius - truth.radius, options.inflationMarginM + options.inflationGrowthMps * h);
  const SensedObstacleReport r = sensed.report();
  EXPECT_EQ(r.tracks, 1);
  EXPECT_GT(r.movingReturns, 0);
}

/** Counts the voxels the known map holds as observed occupied in a box around the obstacle's
 *  path (x in [3, 5], |y| < 2, z in [0.4, 1.6]). */
int occupiedAlongPath(const KnownMap& map) {
  int n = 0;
  for (double x = 3.05; x < 5.0; x += 0.1)
    for (double y = -1.95; y < 2.0; y += 0.1)
      for (double z = 0.45; z < 1.6; z += 0.1) n += map.knowledge({x, y, z}) == VoxelKnowledge::Occupied;
  return n;
}

TEST(SensedObstacles, APassingObstacleLeavesNoGhostWallInTheKnownMap) {
  const DynamicObstacle truth = movingSphere(Eigen::Vector3d(4.0, -2.0, 1.0), Eigen::Vector3d(0.0, 1.5, 0.0));
  SensedObstacles sensed({truth}, body(), SensedObstacleOptions{}, true);
  const RangeSensor sensor = sensorFor(sensed, 7);
  Bounds bounds;
  bounds.min = Eigen::Vector3d(-1.0, -3.0, 0.0);
  bounds.max = Eigen::Vector3d(6.0, 3.0, 2.0);
  KnownMap map(bounds, 0.1, 1.0, body());
  KnownMap ghost(bounds, 0.1, 1.0, body());
  // The same static insert as the flight loop (only scan.hits are occupied) into `map`; the
  // oracle has teeth: the same returns inserted as static hits leave a wall in `ghost` (later
  // rays carve most of it away again, so the largest count over the pass is compared).
  long moving = 0;
  int worst = 0, worstGhost = 0;
  for (double t = 0.0; t <= 2.7; t += sensor.periodS()) {
    const RangeScan s = scanAt(sensor, t);
    sensed.onScan(s, t);
    moving += static_cast<long>(s.movingHits.size());
    map.insertScan(s.origin, s.hits, s.freeEnds, s.maxRangeM);
    std::vector<Eigen::Vector3d> hits = s.hits;
    for (const auto& m : s.movingHits) hits.push_back(m.point);
    ghost.insertScan(s.origin, hits, s.freeEnds, s.maxRangeM);
    worst = std::max(worst, occupiedAlongPath(map));
    worstGhost = std::max(worstGhost, occupiedAlongPath(ghost));
  }
  EXPECT_GT(moving, 100);  // it was seen
  EXPECT_EQ(worst, 0);
  EXPECT_GT(worstGhost, 3);
  EXPECT_GT(occupiedAlongPath(ghost), 0);  // and some of the wall stays after the pass
  EXPECT_EQ(occupiedAlongPath(map), 0);
}

TEST(SensedObstacles, TheTruthCheckUsesTheTrueShapeAtTheGivenTime) {
  // Crosses x = 2 from y = -3 at 1 m/s: at the body's place (2, 0, 1) at t = 3 s.
  const DynamicObstacle truth =
      movingSphere(Eigen::Vector3d(2.0, -3.0, 1.0), Eigen::Vector3d(0.0, 1.0, 0.0), 0.3);
  SensedObstacleOptions known;
  known.motion = SensedObstacleOptions::Motion::Known;
  SensedObstacles sensed({truth}, body(), known, false);
  EXPECT_FALSE(sensed.sensed());
  const Eigen::Quaterniond level = Eigen::Quaterniond::Identity();
  const Eigen::Vector3d p(2.0, 0.0, 1.0);
  EXPECT_TRUE(sensed.truthContact(3.0, p, level, 0.2));
  EXPECT_FALSE(sensed.truthContact(0.0, p, level, 0.2));
  // Contact begins when the centre distance drops to r_body + r_obstacle = 0.5 m: t = 2.5 s.
  EXPECT_FALSE(sensed.truthContact(2.45, p, level, 0.2));
  EXPECT_TRUE(sensed.truthContact(2.55, p, level, 0.2));
  // Known motion plans on the truth itself.
  const std::vector<DynamicObstacle> plan = sensed.forPlanning(1.0, p, 0.2, 0.05);
  ASSERT_EQ(plan.size(), 1u);
  EXPECT_EQ(plan.front().centreAt(2.0), truth.centreAt(2.0));
}

TEST(SensedObstacles, BadSettingsAreInputErrors) {
  const DynamicObstacle truth = movingSphere(Eigen::Vector3d(2.0, -3.0, 1.0), Eigen::Vector3d(0.0, 1.0, 0.0));
  SensedObstacleOptions o;
  o.inflationGrowthMps = -0.1;
  EXPECT_THROW(o.validate(), InputError);
  o = {};
  o.predictionHorizonS = 0.0;
  EXPECT_THROW(o.validate(), InputError);
  o = {};
  o.inflationMarginM = std::nan("");
  EXPECT_THROW(o.validate(), InputError);
  o = {};
  o.motion = SensedObstacleOptions::Motion::Sensed;
  EXPECT_THROW(SensedObstacles({truth}, body(), o, false), InputError);  // sensed without a sensor
  EXPECT_THROW(parseObstacleMotion("guessed", "--motion"), InputError);
  EXPECT_NO_THROW(SensedObstacleOptions{}.validate());
}

}  // namespace
}  // namespace morphplan
