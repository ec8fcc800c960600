// The whole optimizer objective (energy, time, SORR, dynamic/radius/bounds penalties and the
// full-shape safety term through R(a)) against central finite differences, at random points of
// a narrow-gap scene, with and without payload, adaptive and fixed radius.
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "core/robot_model.h"
#include "core/scene_generator.h"
#include "pipeline/planning_query.h"
#include "plugins/optimizers/shape_adaptive_optimizer.h"

namespace morphplan {
namespace {

struct Fixture {
  ScenePtr scene;
  RobotModelPtr robot;
};

const Fixture& fixture() {
  static Fixture f = [] {
    Fixture x;
    SceneGeneratorOptions o;
    o.length = 16.0;
    o.width = 5.0;
    o.wallCount = 2;
    x.scene = std::make_shared<Scene>(generateScene("narrow_gaps", 7, o));
    x.robot = RobotModel::loadDefault();
    return x;
  }();
  return f;
}

PlanningProblem makeProblem(RadiusMode mode, bool payload) {
  PipelineConfig cfg;
  cfg.path = "test";
  cfg.radiusMode = mode;
  cfg.fixedRadius = 0.17;
  cfg.usePayload = payload;
  return makePlanningProblem(fixture().scene, fixture().robot, cfg);
}

// A straight warm start through the walls, so the safety term is active.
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

// A start in flight (a stitched replan): every start derivative non-zero.
void setMovingStart(PlanningProblem& p) {
  p.startVelocity = Eigen::Vector3d(0.8, 0.3, -0.1);
  p.startAcceleration = Eigen::Vector3d(0.5, -0.4, 0.2);
  p.startJerk = Eigen::Vector3d(1.2, 0.7, -0.9);
  p.startRadiusRate = -0.05;
  p.stitchedStart = true;
}

void checkGradient(RadiusMode mode, bool payload, PenaltyKind kind, ShapeAdaptiveOptions options = {},
                   bool movingStart = false) {
  const PlanningProblem problem = makeProblem(mode, payload);
  options.penalty = kind;
  options.warmStart.pieceLength = 1.5;
  options.samplesPerPiece = 8;
  // Tight limits so the dynamic and radius terms are active too.
  PlanningProblem tight = problem;
  tight.limits.maxVel = 1.0;
  tight.limits.maxAcc = 0.5;
  tight.limits.maxRadiusRate = 0.01;
  tight.limits.maxRadiusAcc = 0.01;
  if (movingStart) setMovingStart(tight);
  Eigen::VectorXd x0;
  MincoObjective objective = makeObjective(tight, options, straightLine(tight, 6), x0);
  const int n = objective.dimension();
  if (movingStart) {
    // The head really is the moving start (else the test would check the classic head).
    const PiecewiseTrajectory traj = objective.trajectory(x0.data());
    ASSERT_TRUE(objective.minco().headJerkFixed());
    EXPECT_LT((traj.evaluate(0.0, 2).head<3>() - tight.startAcceleration).norm(), 1e-9);
    EXPECT_LT((traj.evaluate(0.0, 3).head<3>() - tight.startJerk).norm(), 1e-9);
    const double rate = mode == RadiusMode::Adaptive ? tight.startRadiusRate : 0.0;
    EXPECT_NEAR(traj.evaluate(0.0, 1)(3), rate, 1e-12);
  }
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0.0, 1.0);
  int safetyActive = 0;
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd x = x0;
    for (int i = 0; i < n; ++i) x(i) += (i < objective.pieceCount() ? 0.1 : 0.05) * noise(rng);
    ObjectiveBreakdown b;
    Eigen::VectorXd g(n);
    objective.evaluate(x.data(), g.data(), &b);
    if (b.samples.safety > 0.0) ++safetyActive;
    EXPECT_GT(b.samples.dynamics, 0.0);
    if (mode == RadiusMode::Adaptive) {
      EXPECT_GT(b.samples.radius, 0.0);
    }
    Eigen::VectorXd fd(n);
    const double h = 1e-6;
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd xp = x, xm = x;
      xp(i) += h;
      xm(i) -= h;
      fd(i) = (objective.evaluate(xp.data(), nullptr) - objective.evaluate(xm.data(), nullptr)) / (2 * h);
    }
    const double rel = (g - fd).norm() / fd.norm();
    EXPECT_LE(rel, 1e-5) << "trial " << trial << " mode " << toString(mode) << " payload " << payload;
  }
  EXPECT_GT(safetyActive, 0) << "the safety term was never active: the test would not cover it";
}

TEST(ObjectiveGradient, AdaptiveMatchesFiniteDifferences) {
  checkGradient(RadiusMode::Adaptive, false, PenaltyKind::SmoothedL1);
}
TEST(ObjectiveGradient, AdaptiveCubicMatchesFiniteDifferences) {
  checkGradient(RadiusMode::Adaptive, false, PenaltyKind::Cubic);
}
TEST(ObjectiveGradient, AdaptiveWithPayloadMatchesFiniteDifferences) {
  checkGradient(RadiusMode::Adaptive, true, PenaltyKind::SmoothedL1);
}
TEST(ObjectiveGradient, FixedRadiusWithPayloadMatchesFiniteDifferences) {
  checkGradient(RadiusMode::Fixed, true, PenaltyKind::SmoothedL1);
}
TEST(ObjectiveGradient, MovingStartAdaptiveMatchesFiniteDifferences) {
  checkGradient(RadiusMode::Adaptive, false, PenaltyKind::SmoothedL1, {}, true);
}
TEST(ObjectiveGradient, MovingStartFixedRadiusWithPayloadMatchesFiniteDifferences) {
  checkGradient(RadiusMode::Fixed, true, PenaltyKind::SmoothedL1, {}, true);
}
TEST(ObjectiveGradient, MaxSizeMatchesFiniteDifferences) {
  checkGradient(RadiusMode::MaxSize, false, PenaltyKind::SmoothedL1);
}
// The shipped settings: a wider smoothing of the speed and acceleration terms than of the
// safety term (penalty_epsilon_dynamics), weights as shipped, with and without payload.
ShapeAdaptiveOptions shippedOptions() {
  const PipelineConfig cfg =
      loadPipeline(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/pipelines/shape_adaptive.yaml");
  ShapeAdaptiveOptions o =
      ShapeAdaptiveOptions::fromParams(Params(cfg.optimizer.params, "shape_adaptive.yaml"));
  EXPECT_NE(o.penaltyEpsilonDynamics, o.penaltyEpsilon) << "the test would not cover the separate width";
  return o;
}
TEST(ObjectiveGradient, ShippedSettingsMatchFiniteDifferences) {
  checkGradient(RadiusMode::Adaptive, false, PenaltyKind::SmoothedL1, shippedOptions());
}
TEST(ObjectiveGradient, ShippedSettingsWithPayloadMatchFiniteDifferences) {
  checkGradient(RadiusMode::Adaptive, true, PenaltyKind::SmoothedL1, shippedOptions());
}
TEST(ObjectiveGradient, ShippedSettingsMovingStartMatchFiniteDifferences) {
  checkGradient(RadiusMode::Adaptive, false, PenaltyKind::SmoothedL1, shippedOptions(), true);
}

}  // namespace
}  // namespace morphplan
