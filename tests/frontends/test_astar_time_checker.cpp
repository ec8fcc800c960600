// The A*'s moving-obstacle checks (plugins/frontends/astar_time_checker.*) with their culls (a
// cheap vertical-cylinder bound per obstacle, obstacles dropped for sub-intervals once their
// bound keeps the margin) against the brute-force oracle: the same interval bisection bounding
// every obstacle exactly on every sub-interval (MovingObstacleSet::clearanceLowerBound and
// clearance). The culls are meant to be exact, so every decision must agree.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>
#include <utility>
#include <vector>

#include "plugins/frontends/astar_time_checker.h"

namespace morphplan {
namespace {

using Vec4 = Eigen::Vector4d;

// The bisection without culls (the checker before them), for x(t) = p0 + v0 t + u t^2 / 2.
bool bruteForceFree(const MovingObstacleSet& set, double margin, const Vec4& p0, const Vec4& v0,
                    const Vec4& u, double tau, double t0) {
  const Vec4 v1 = v0 + u * tau;
  const double speed =
      std::max(v0.head<3>().norm(), v1.head<3>().norm()) + std::max(std::abs(v0[3]), std::abs(v1[3]));
  std::vector<std::pair<double, double>> stack{{0.0, tau}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    const Vec4 x = p0 + v0 * mid + 0.5 * u * mid * mid;
    if (set.clearanceLowerBound(x.head<3>(), x[3], t0 + a, t0 + b) - speed * half >= margin) continue;
    if (half < 0.5 * AStarTimeChecker::kMinStepS || set.clearance(x.head<3>(), x[3], t0 + mid) < margin)
      return false;
    stack.emplace_back(mid, b);
    stack.emplace_back(a, mid);
  }
  return true;
}

std::vector<DynamicObstacle> randomObstacles(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> pos(-3.0, 3.0), vel(-1.5, 1.5), size(0.2, 0.8), pick(0.0, 1.0);
  std::vector<DynamicObstacle> out;
  for (int i = 0; i < count; ++i) {
    DynamicObstacle o;
    const double s = pick(rng);
    o.shape = s < 0.33 ? DynamicObstacle::Shape::Sphere
                       : (s < 0.66 ? DynamicObstacle::Shape::Box : DynamicObstacle::Shape::Cylinder);
    o.radius = 0.5 * size(rng);
    o.height = 2.0 * size(rng);
    o.size = Eigen::Vector3d(size(rng), size(rng), 2.0 * size(rng));
    o.motion.start = Eigen::Vector3d(pos(rng), pos(rng), 1.0 + 0.3 * pos(rng));
    o.motion.velocity = Eigen::Vector3d(vel(rng), vel(rng), 0.2 * vel(rng));
    if (pick(rng) < 0.5) {  // some bounce inside a box round their start
      o.motion.kind = ObstacleMotion::Kind::Bounce;
      o.motion.boxMin = o.motion.start - Eigen::Vector3d(1.0, 1.0, 0.3);
      o.motion.boxMax = o.motion.start + Eigen::Vector3d(1.0, 1.0, 0.3);
    }
    out.push_back(o);
  }
  return out;
}

PlanningProblem problemWith(const std::vector<DynamicObstacle>& obstacles, const BodyShape& shape,
                            double margin) {
  PlanningProblem pb;
  pb.safetyMargin = margin;
  pb.collision.moving = std::make_shared<MovingObstacleSet>(obstacles, shape);
  return pb;
}

void expectSameDecisions(const BodyShape& shape, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-3.0, 3.0), vel(-2.0, 2.0), acc(-3.0, 3.0), rad(0.13, 0.3),
      dur(0.05, 1.5), time(0.0, 10.0);
  int free = 0, blocked = 0;
  for (int scene = 0; scene < 20; ++scene) {
    const double margin = 0.05 + 0.05 * (scene % 3);
    const std::vector<DynamicObstacle> obstacles = randomObstacles(rng, 1 + scene % 12);
    const PlanningProblem pb = problemWith(obstacles, shape, margin);
    const AStarTimeChecker checker(pb);
    ASSERT_TRUE(checker.active());
    for (int i = 0; i < 200; ++i) {
      const Vec4 p0(pos(rng), pos(rng), 1.0 + 0.2 * pos(rng), rad(rng));
      const Vec4 v0(vel(rng), vel(rng), 0.2 * vel(rng), 0.1 * vel(rng));
      const Vec4 u(acc(rng), acc(rng), 0.2 * acc(rng), 0.1 * acc(rng));
      const double tau = dur(rng), t0 = time(rng);
      const bool expected = bruteForceFree(*pb.collision.moving, margin, p0, v0, u, tau, t0);
      ASSERT_EQ(checker.primitiveFree(p0, v0, u, tau, t0), expected)
          << "scene " << scene << " primitive " << i;
      (expected ? free : blocked) += 1;
      // threatened(): the cheap bound settles far obstacles, the decision is the exact one's.
      const double threat = pb.collision.moving->clearanceLowerBound(p0.head<3>(), p0[3], t0,
                                                                     t0 + AStarTimeChecker::kThreatHorizonS);
      ASSERT_EQ(checker.threatened(p0, t0), threat < margin + AStarTimeChecker::kThreatDistanceM);
    }
  }
  // Both outcomes are common, so agreement is not trivial.
  EXPECT_GT(free, 300);
  EXPECT_GT(blocked, 300);
}

TEST(AStarTimeChecker, CulledChecksDecideAsTheBruteForceBisection) {
  expectSameDecisions(BodyShape{0.1, std::nullopt}, 17u);
}

TEST(AStarTimeChecker, CulledChecksDecideAsTheBruteForceBisectionWithAPayload) {
  Payload payload;
  payload.offset = Eigen::Vector3d(0.05, -0.02, -0.25);
  expectSameDecisions(BodyShape{0.1, payload}, 29u);
  payload.shape = Payload::Shape::Cylinder;
  expectSameDecisions(BodyShape{0.1, payload}, 31u);
}

// obstacleLowerBound: at or above the cutoff exactly when the exact term is, and the exact term
// itself below it.
TEST(MovingObstacleSet, ObstacleLowerBoundIsExactBelowTheCutoff) {
  std::mt19937 rng(5u);
  std::uniform_real_distribution<double> pos(-3.0, 3.0), rad(0.13, 0.3), time(0.0, 5.0), cut(-0.2, 2.0);
  Payload payload;
  const std::vector<DynamicObstacle> obstacles = randomObstacles(rng, 12);
  for (const BodyShape& shape : {BodyShape{0.1, std::nullopt}, BodyShape{0.1, payload}}) {
    const MovingObstacleSet set(obstacles, shape);
    int cheap = 0;
    for (int i = 0; i < 5000; ++i) {
      const Eigen::Vector3d p(pos(rng), pos(rng), 1.0 + 0.3 * pos(rng));
      const double r = rad(rng), t0 = time(rng), t1 = t0 + 0.5 * time(rng), cutoff = cut(rng);
      const std::size_t k = static_cast<std::size_t>(i) % obstacles.size();
      const double exact = MovingObstacleSet({obstacles[k]}, shape).clearanceLowerBound(p, r, t0, t1);
      const double got = set.obstacleLowerBound(k, p, r, t0, t1, cutoff);
      ASSERT_LE(got, exact);
      ASSERT_EQ(got >= cutoff, exact >= cutoff);
      if (got < cutoff) {
        ASSERT_EQ(got, exact);
      }
      if (got < exact) ++cheap;
      ASSERT_EQ(set.obstacleClearance(k, p, r, t0),
                MovingObstacleSet({obstacles[k]}, shape).clearance(p, r, t0));
    }
    EXPECT_GT(cheap, 500);  // the cheap bound does settle many
  }
}

}  // namespace
}  // namespace morphplan
