// The obstacle tracker (pipeline/obstacle_tracker.*) on scans of the shipped depth camera (noise
// and dropout on) watching analytic moving shapes: the centre estimate's bias, convergence of the
// velocity on a constant-velocity sphere, containment of the truth in the inflated prediction at
// the horizon over seeded trials, counted wrong predictions for a bouncing obstacle, unlabelled
// detections, dropping and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tracking_test_util.h"

namespace morphplan {
namespace {

using test::movingSphere;
using test::trackerFor;
using test::Watcher;

// Feeds scans at the camera rate from t0 to t1 (inclusive of t0).
void feed(ObstacleTracker& tracker, const Watcher& w, double t0, double t1) {
  const double dt = w.sensor.periodS();
  for (int k = 0; t0 + k * dt <= t1 + 1e-9; ++k) tracker.update(w.scan(t0 + k * dt), t0 + k * dt);
}

TEST(ObstacleTracker, CentreEstimateBiasIsSmallForASphere) {
  // A static sphere at several places in view: the estimate from one scan against the truth.
  double worst = 0.0, sum = 0.0;
  int n = 0;
  std::size_t returns = 0;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 3; ++j) {
      const DynamicObstacle o = movingSphere(Eigen::Vector3d(2.5 + 0.5 * i, -0.8 + 0.8 * j, 1.0 + 0.1 * j),
                                             Eigen::Vector3d::Zero());
      const Watcher w({o}, 3);
      const RangeScan s = w.scan(0.0);
      std::vector<Eigen::Vector3d> points;
      for (const auto& r : s.movingHits) points.push_back(r.point);
      ASSERT_FALSE(points.empty());
      returns += points.size();
      const double e = (ObstacleTracker::centreEstimate(points, s.origin, o) - o.motion.start).norm();
      worst = std::max(worst, e);
      sum += e;
      ++n;
    }
  RecordProperty("mean_bias_m", std::to_string(sum / n));
  RecordProperty("max_bias_m", std::to_string(worst));
  RecordProperty("mean_returns", std::to_string(static_cast<double>(returns) / n));
  EXPECT_LT(sum / n, 0.12);
  EXPECT_LT(worst, 0.2);
}

TEST(ObstacleTracker, ConvergesOnAConstantVelocitySphere) {
  const Eigen::Vector3d v(-0.3, 1.0, 0.0);
  const DynamicObstacle o = movingSphere(Eigen::Vector3d(4.0, -1.5, 1.0), v);
  const Watcher w({o}, 5);
  ObstacleTracker tracker(trackerFor({o}));
  feed(tracker, w, 0.0, 2.0);  // 31 scans
  ASSERT_EQ(tracker.tracks().size(), 1u);
  const ObstacleTrack& t = tracker.tracks().front();
  EXPECT_EQ(t.label, 0);
  EXPECT_GE(t.observations, 25);
  EXPECT_LT((t.filter.velocity() - v).norm(), 0.25);
  EXPECT_LT((t.filter.position() - o.centreAt(t.filter.timeS())).norm(), 0.15);
}

// One seeded trial: a sphere crossing the view at a random constant velocity, tracked for 1.5 s,
// then predicted 1 s ahead. Returns whether the true sphere is inside the inflated prediction at
// the horizon.
bool containedAtHorizon(std::uint64_t seed, double& errorM, double& inflationM) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double speed = 0.75 + 0.75 * u(rng);  // 0 .. 1.5 m/s
  const double heading = M_PI * u(rng);
  const Eigen::Vector3d v(speed * std::cos(heading), speed * std::sin(heading), 0.1 * u(rng));
  // Placed so that it is at (3.5, 0, 1) half way through the 2.5 s trial (in view throughout).
  const Eigen::Vector3d mid(3.5 + 0.5 * u(rng), 0.4 * u(rng), 1.0);
  const DynamicObstacle o = movingSphere(mid - 1.25 * v, v, 0.3 + 0.1 * (u(rng) + 1.0));
  const Watcher w({o}, seed);
  ObstacleTracker tracker(trackerFor({o}));
  feed(tracker, w, 0.0, 1.5);
  const double from = tracker.tracks().front().filter.timeS(), horizon = 1.0;
  const std::vector<DynamicObstacle> p = tracker.predict(from, horizon);
  const Eigen::Vector3d e = o.centreAt(from + horizon) - p.front().centreAt(from + horizon);
  errorM = e.norm();
  inflationM = p.front().radius - o.radius;
  return errorM <= inflationM;
}

TEST(ObstacleTracker, InflatedPredictionContainsTheTruthAtTheHorizon) {
  int contained = 0, trials = 60;
  double worst = 0.0, inflation = 0.0;
  for (int s = 0; s < trials; ++s) {
    double e = 0.0, grown = 0.0;
    contained += containedAtHorizon(1000 + s, e, grown) ? 1 : 0;
    worst = std::max(worst, e);
    inflation += grown / trials;
  }
  RecordProperty("mean_inflation_m", std::to_string(inflation));
  RecordProperty("contained", contained);
  RecordProperty("worst_error_m", std::to_string(worst));
  EXPECT_GE(contained, static_cast<int>(std::ceil(0.95 * trials)));
}

TEST(ObstacleTracker, ScoresPredictionsAgainstTheTruth) {
  const DynamicObstacle o = movingSphere(Eigen::Vector3d(4.0, -1.2, 1.0), Eigen::Vector3d(0.0, 0.8, 0.0));
  const Watcher w({o}, 9);
  ObstacleTracker tracker(trackerFor({o}));
  tracker.setTruth({o});
  const double dt = w.sensor.periodS();
  for (int k = 0; k <= 45; ++k) {
    tracker.update(w.scan(k * dt), k * dt);
    if (k >= 10) tracker.predict(k * dt, 1.0);
  }
  const PredictionErrorStats s = tracker.errors();
  // Every prediction made at scan k is scored at the scans in (k, k + 15]: 35 predictions.
  EXPECT_GT(s.samples, 300u);
  EXPECT_LE(s.p50M, s.p95M);
  EXPECT_LE(s.p95M, s.maxM);
  EXPECT_GT(s.maxM, 0.0);
  EXPECT_LT(s.p95M, 0.4);
  EXPECT_LE(s.shapeEscapeFraction(), 0.05);
  EXPECT_LE(s.centreEscapes, s.shapeEscapes);
}

// A sphere bouncing between x = 2.5 and x = 5 at 1.5 m/s (and a constant-velocity twin that never
// turns): predictions made before a bounce put the sphere on the wrong side and are counted.
TEST(ObstacleTracker, ABouncingObstacleCausesCountedWrongPredictions) {
  const auto run = [](bool bounce) {
    DynamicObstacle o = movingSphere(Eigen::Vector3d(3.0, 0.0, 1.0), Eigen::Vector3d(1.5, 0.0, 0.0), 0.3);
    if (bounce) {
      o.motion.kind = ObstacleMotion::Kind::Bounce;
      o.motion.boxMin = Eigen::Vector3d(2.5, -1.0, 0.5);
      o.motion.boxMax = Eigen::Vector3d(5.0, 1.0, 1.5);
    }
    const Watcher w({o}, 11);
    ObstacleTracker tracker(trackerFor({o}));
    tracker.setTruth({o});
    const double dt = w.sensor.periodS();
    for (int k = 0; k <= 30; ++k) {  // 2 s: one bounce at x = 5 after 1.33 s
      tracker.update(w.scan(k * dt), k * dt);
      tracker.predict(k * dt, 1.0);
    }
    return tracker.errors();
  };
  const PredictionErrorStats bouncing = run(true), straight = run(false);
  EXPECT_GT(bouncing.shapeEscapes, 10u);
  RecordProperty("bouncing_escapes", static_cast<int>(bouncing.shapeEscapes));
  RecordProperty("straight_escapes", static_cast<int>(straight.shapeEscapes));
  RecordProperty("samples", static_cast<int>(bouncing.samples));
  EXPECT_GT(bouncing.shapeEscapes, 4 * straight.shapeEscapes + 10);
  EXPECT_GT(bouncing.maxM, 1.0);  // the reflected sphere ends up metres from the straight guess
  EXPECT_GT(bouncing.centreEscapes, 0u);
}

// The same bounce with the bounds known (the truth's bounce box grown by the radius: the box
// the whole sphere stays in): the tracker reflects its filter and its predictions off them, so
// the post-bounce path stays inside the inflated predictions about as often as a straight one.
TEST(ObstacleTracker, KnownBoundsCoverTheBouncedPath) {
  const auto run = [](bool bounce, bool bounds) {
    DynamicObstacle o = movingSphere(Eigen::Vector3d(3.0, 0.0, 1.0), Eigen::Vector3d(1.5, 0.0, 0.0), 0.3);
    o.motion.kind = ObstacleMotion::Kind::Bounce;
    o.motion.boxMin = Eigen::Vector3d(2.5, -1.0, 0.5);
    o.motion.boxMax = Eigen::Vector3d(bounce ? 5.0 : 50.0, 1.0, 1.5);
    const Watcher w({o}, 11);
    ObstacleTrackerConfig config = trackerFor({o});
    if (bounds)
      config.bounds = Bounds{o.motion.boxMin - Eigen::Vector3d::Constant(0.3),
                             o.motion.boxMax + Eigen::Vector3d::Constant(0.3)};
    ObstacleTracker tracker(config);
    tracker.setTruth({o});
    const double dt = w.sensor.periodS();
    for (int k = 0; k <= 30; ++k) {
      tracker.update(w.scan(k * dt), k * dt);
      tracker.predict(k * dt, 1.0);
    }
    return tracker.errors();
  };
  const PredictionErrorStats blind = run(true, false), aware = run(true, true), straight = run(false, true);
  RecordProperty("bounds_unknown_escapes", static_cast<int>(blind.shapeEscapes));
  RecordProperty("bounds_known_escapes", static_cast<int>(aware.shapeEscapes));
  RecordProperty("straight_escapes", static_cast<int>(straight.shapeEscapes));
  EXPECT_GT(blind.shapeEscapes, 10u);
  EXPECT_LE(aware.shapeEscapes, straight.shapeEscapes + 3);
  EXPECT_LT(10 * aware.shapeEscapes, blind.shapeEscapes);
}

TEST(ObstacleTracker, UnlabelledAndRelabelledDetectionsKeepTheirTrack) {
  const Eigen::Vector3d v(0.0, 1.0, 0.0);
  const DynamicObstacle o = movingSphere(Eigen::Vector3d(3.5, -1.5, 1.0), v, 0.4);
  const Watcher w({o}, 13);
  ObstacleTrackerConfig c = trackerFor({o, o});
  c.unlabelledShape = o;
  ObstacleTracker tracker(c);
  const double dt = w.sensor.periodS();
  for (int k = 0; k <= 30; ++k) {
    RangeScan s = w.scan(k * dt);
    for (auto& r : s.movingHits) r.obstacle = k < 10 ? 0 : (k < 20 ? -1 : 1);  // labelled, none, another
    tracker.update(s, k * dt);
    ASSERT_EQ(tracker.tracks().size(), 1u) << "scan " << k;
  }
  const ObstacleTrack& t = tracker.tracks().front();
  EXPECT_EQ(t.id, 0);
  EXPECT_EQ(t.label, 1);
  EXPECT_GE(t.observations, 28);
  EXPECT_LT((t.filter.velocity() - v).norm(), 0.3);
}

TEST(ObstacleTracker, TwoObstaclesGiveTwoTracksAndUnseenTracksAreDropped) {
  const std::vector<DynamicObstacle> obstacles{
      movingSphere(Eigen::Vector3d(3.0, -1.0, 1.0), Eigen::Vector3d(0.0, 0.5, 0.0)),
      movingSphere(Eigen::Vector3d(4.5, 1.0, 1.0), Eigen::Vector3d(0.0, -0.5, 0.0))};
  const Watcher w(obstacles, 17);
  ObstacleTracker tracker(trackerFor(obstacles));
  feed(tracker, w, 0.0, 1.0);
  ASSERT_EQ(tracker.tracks().size(), 2u);
  EXPECT_EQ(tracker.predict(1.0, 0.5).size(), 2u);
  RangeScan blind;
  blind.blind = true;
  tracker.update(blind, 1.0 + 0.5 * tracker.config().dropAfterS);
  EXPECT_EQ(tracker.tracks().size(), 2u);
  tracker.update(blind, 1.1 + tracker.config().dropAfterS);
  EXPECT_TRUE(tracker.tracks().empty());
}

TEST(ObstacleTracker, InflationGrowsWithThePredictionTime) {
  const DynamicObstacle o = movingSphere(Eigen::Vector3d(4.0, -1.0, 1.0), Eigen::Vector3d(0.0, 1.0, 0.0));
  const Watcher w({o}, 19);
  ObstacleTracker tracker(trackerFor({o}));
  feed(tracker, w, 0.0, 1.0);
  const ObstacleTrack& t = tracker.tracks().front();
  double last = 0.0;
  for (double dt = 0.0; dt <= 3.0; dt += 0.25) {
    const double inflation = tracker.inflationAfter(t, dt);
    EXPECT_GT(inflation, last);
    last = inflation;
  }
  const double from = t.filter.timeS();
  EXPECT_NEAR(tracker.predict(from, 2.0).front().radius, o.radius + tracker.inflationAfter(t, 2.0), 1e-12);
}

TEST(ObstacleTracker, SameScansGiveTheSamePredictions) {
  const auto run = []() {
    const DynamicObstacle o = movingSphere(Eigen::Vector3d(4.0, -1.0, 1.0), Eigen::Vector3d(0.2, 1.0, 0.0));
    const Watcher w({o}, 23);
    ObstacleTracker tracker(trackerFor({o}));
    tracker.setTruth({o});
    std::vector<double> out;
    for (int k = 0; k <= 20; ++k) {
      tracker.update(w.scan(k / 15.0), k / 15.0);
      for (const DynamicObstacle& p : tracker.predict(k / 15.0, 1.0)) {
        out.insert(out.end(), {p.radius, p.motion.start.x(), p.motion.start.y(), p.motion.velocity.y()});
      }
    }
    const PredictionErrorStats s = tracker.errors();
    out.insert(out.end(), {static_cast<double>(s.samples), s.p50M, s.p95M, s.maxM});
    return out;
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
}  // namespace morphplan
