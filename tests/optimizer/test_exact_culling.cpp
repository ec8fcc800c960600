// The optimizer objective's exact culling (SafetyCullCache: centre queries skipped by a bound
// from the sample's last query; the Bernstein hull test before the radius extrema search) must
// not change a single bit of value or gradient: an objective that has seen other points (warm
// caches) against a fresh copy that has not, along a random walk of small and large steps.
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "core/robot_model.h"
#include "core/scene_generator.h"
#include "pipeline/planning_query.h"
#include "plugins/optimizers/shape_adaptive_optimizer.h"

namespace morphplan {
namespace {

PlanningProblem makeProblem(RadiusMode mode, bool payload) {
  SceneGeneratorOptions o;
  o.length = 16.0;
  o.width = 5.0;
  o.wallCount = 2;
  static ScenePtr scene = std::make_shared<Scene>(generateScene("narrow_gaps", 7, o));
  PipelineConfig cfg;
  cfg.path = "test";
  cfg.radiusMode = mode;
  cfg.fixedRadius = 0.17;
  cfg.usePayload = payload;
  return makePlanningProblem(scene, RobotModel::loadDefault(), cfg);
}

// A straight warm start through the walls, so some samples are near obstacles, most far.
FrontEndResult straightLine(const PlanningProblem& p, int n) {
  FrontEndResult fe;
  fe.status = PlanStatus::Success;
  for (int i = 0; i <= n; ++i) {
    Waypoint w;
    const double u = double(i) / n;
    w.t = 8.0 * u;
    w.p = (1 - u) * p.startPosition + u * p.goalPosition;
    w.r = 0.15 + 0.04 * std::sin(3.0 * u);
    fe.waypoints.push_back(w);
  }
  return fe;
}

void checkCullingIsExact(RadiusMode mode, bool payload) {
  const PlanningProblem problem = makeProblem(mode, payload);
  ShapeAdaptiveOptions options;
  options.warmStart.pieceLength = 1.5;
  Eigen::VectorXd x0;
  MincoObjective warm = makeObjective(problem, options, straightLine(problem, 6), x0);
  const int n = warm.dimension();
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  Eigen::VectorXd x = x0;
  int safetyActive = 0, radiusActive = 0;
  for (int step = 0; step < 60; ++step) {
    // Mostly line-search sized steps, now and then a jump that must invalidate the bounds.
    const double size = step % 10 == 9 ? 0.3 : 0.01;
    for (int i = 0; i < n; ++i) x(i) += size * noise(rng);
    MincoObjective fresh = makeObjective(problem, options, straightLine(problem, 6), x0);
    Eigen::VectorXd gWarm(n), gFresh(n);
    ObjectiveBreakdown bWarm, bFresh;
    const double vWarm = warm.evaluate(x.data(), gWarm.data(), &bWarm);
    const double vFresh = fresh.evaluate(x.data(), gFresh.data(), &bFresh);
    ASSERT_EQ(vWarm, vFresh) << "step " << step;
    for (int i = 0; i < n; ++i) ASSERT_EQ(gWarm(i), gFresh(i)) << "step " << step << " variable " << i;
    if (bFresh.samples.safety > 0.0) ++safetyActive;
    if (bFresh.samples.radius > 0.0) ++radiusActive;
    EXPECT_EQ(fresh.culledCentreQueries(), 0);
  }
  // The test covers what it claims: culling happened, and the terms it guards were active.
  EXPECT_GT(warm.culledCentreQueries(), 0);
  EXPECT_GT(safetyActive, 0);
  if (mode == RadiusMode::Adaptive) {
    EXPECT_GT(radiusActive, 0);
  }
}

TEST(ExactCulling, AdaptiveGivesTheSameBits) {
  checkCullingIsExact(RadiusMode::Adaptive, false);
}
TEST(ExactCulling, AdaptiveWithPayloadGivesTheSameBits) {
  checkCullingIsExact(RadiusMode::Adaptive, true);
}
TEST(ExactCulling, MaxSizeGivesTheSameBits) {
  checkCullingIsExact(RadiusMode::MaxSize, false);
}

}  // namespace
}  // namespace morphplan
