// The optimizer objective with moving obstacles (issue 17): the whole objective against central
// finite differences when obstacles cross the warm start at the times it passes them (so the
// gradient by the piece durations carries the obstacle clock), with and without payload, and
// the moving term's own checks: it is zero when the obstacles are away at the sample times, and
// the start time shifts it.
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "core/robot_model.h"
#include "core/scene_generator.h"
#include "pipeline/planning_query.h"
#include "plugins/optimizers/moving_safety.h"
#include "plugins/optimizers/shape_adaptive_optimizer.h"

namespace morphplan {
namespace {

constexpr double kDuration = 8.0;

ScenePtr baseScene() {
  static ScenePtr scene = [] {
    SceneGeneratorOptions o;
    o.length = 16.0;
    o.width = 5.0;
    o.wallCount = 2;
    return std::make_shared<Scene>(generateScene("narrow_gaps", 7, o));
  }();
  return scene;
}

// Obstacles that reach the straight start-goal line at the warm start's times u T: a box, a
// cylinder and a sphere moving sideways (y) and one moving along the line.
std::vector<DynamicObstacle> crossers(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  std::vector<DynamicObstacle> out;
  const double us[] = {0.2, 0.45, 0.7, 0.85};
  const DynamicObstacle::Shape shapes[] = {DynamicObstacle::Shape::Box, DynamicObstacle::Shape::Cylinder,
                                           DynamicObstacle::Shape::Sphere, DynamicObstacle::Shape::Box};
  for (int k = 0; k < 4; ++k) {
    DynamicObstacle o;
    o.shape = shapes[k];
    o.size = Eigen::Vector3d(0.3, 0.4, 0.5);
    o.radius = 0.25;
    o.height = 0.6;
    const Eigen::Vector3d onLine = a + us[k] * (b - a);
    const double tHit = us[k] * kDuration;
    o.motion.velocity = k == 3 ? Eigen::Vector3d(-0.4, 0.1, 0.05) : Eigen::Vector3d(0.0, 0.6, 0.1);
    o.motion.start = onLine - o.motion.velocity * tHit + Eigen::Vector3d(0.0, 0.05, 0.0);
    out.push_back(o);
  }
  return out;
}

PlanningProblem makeProblem(RadiusMode mode, bool payload, bool moving) {
  auto scene = std::make_shared<Scene>(*baseScene());
  PipelineConfig cfg;
  cfg.path = "test";
  cfg.radiusMode = mode;
  cfg.fixedRadius = 0.17;
  cfg.usePayload = payload;
  PlanningProblem p = makePlanningProblem(scene, RobotModel::loadDefault(), cfg);
  if (moving) {
    scene->dynamicObstacles = crossers(p.startPosition, p.goalPosition);
    p.collision.moving =
        std::make_shared<MovingObstacleSet>(scene->dynamicObstacles, p.collision.clearance->shape());
  }
  return p;
}

FrontEndResult straightLine(const PlanningProblem& p, int n) {
  FrontEndResult fe;
  fe.status = PlanStatus::Success;
  for (int i = 0; i <= n; ++i) {
    Waypoint w;
    const double u = double(i) / n;
    w.t = kDuration * u;
    w.p = (1 - u) * p.startPosition + u * p.goalPosition;
    w.r = 0.15 + 0.04 * std::sin(3.0 * u);
    fe.waypoints.push_back(w);
  }
  return fe;
}

ShapeAdaptiveOptions testOptions() {
  ShapeAdaptiveOptions options;
  options.warmStart.pieceLength = 1.5;
  options.samplesPerPiece = 8;
  return options;
}

// Safety part of the breakdown at x, with the moving obstacles as configured.
double safetyAt(MincoObjective& objective, const Eigen::VectorXd& x) {
  ObjectiveBreakdown b;
  objective.evaluate(x.data(), nullptr, &b);
  return b.samples.safety;
}

void checkGradient(RadiusMode mode, bool payload) {
  const PlanningProblem problem = makeProblem(mode, payload, true);
  Eigen::VectorXd x0;
  MincoObjective objective = makeObjective(problem, testOptions(), straightLine(problem, 6), x0);
  const PlanningProblem staticOnly = makeProblem(mode, payload, false);
  Eigen::VectorXd y0;
  MincoObjective staticObjective = makeObjective(staticOnly, testOptions(), straightLine(staticOnly, 6), y0);
  const int n = objective.dimension();
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd x = x0;
    for (int i = 0; i < n; ++i) x(i) += (i < objective.pieceCount() ? 0.05 : 0.03) * noise(rng);
    // The moving obstacles add to the safety term here (the test covers them).
    EXPECT_GT(safetyAt(objective, x), safetyAt(staticObjective, x) + 1.0) << "trial " << trial;
    Eigen::VectorXd g(n), fd(n);
    objective.evaluate(x.data(), g.data());
    const double h = 1e-6;
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd xp = x, xm = x;
      xp(i) += h;
      xm(i) -= h;
      fd(i) = (objective.evaluate(xp.data(), nullptr) - objective.evaluate(xm.data(), nullptr)) / (2 * h);
    }
    EXPECT_LE((g - fd).norm() / fd.norm(), 1e-5) << "trial " << trial;
    // The duration entries on their own (the obstacle clock lives there).
    const int m = objective.pieceCount();
    EXPECT_LE((g.head(m) - fd.head(m)).norm(), 1e-5 * std::max(1.0, fd.head(m).norm())) << "trial " << trial;
  }
}

TEST(MovingObjective, AdaptiveMatchesFiniteDifferences) {
  checkGradient(RadiusMode::Adaptive, false);
}
TEST(MovingObjective, AdaptiveWithPayloadMatchesFiniteDifferences) {
  checkGradient(RadiusMode::Adaptive, true);
}
TEST(MovingObjective, MaxSizeMatchesFiniteDifferences) {
  checkGradient(RadiusMode::MaxSize, false);
}

// Flown 30 s later, the crossers have long passed the line: the moving term vanishes.
TEST(MovingObjective, StartTimeMovesTheObstacles) {
  PlanningProblem problem = makeProblem(RadiusMode::Adaptive, false, true);
  const PlanningProblem staticOnly = makeProblem(RadiusMode::Adaptive, false, false);
  Eigen::VectorXd x0, y0;
  MincoObjective now = makeObjective(problem, testOptions(), straightLine(problem, 6), x0);
  problem.startTimeS = 30.0;
  MincoObjective later = makeObjective(problem, testOptions(), straightLine(problem, 6), x0);
  MincoObjective none = makeObjective(staticOnly, testOptions(), straightLine(staticOnly, 6), y0);
  EXPECT_GT(safetyAt(now, x0), safetyAt(none, x0) + 1.0);
  EXPECT_DOUBLE_EQ(safetyAt(later, x0), safetyAt(none, x0));
}

}  // namespace
}  // namespace morphplan
