// Each sampled penalty's gradient with respect to the flat state against central differences,
// one term at a time (the others weighted zero), and the penalty shapes themselves.
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "core/flatness.h"
#include "core/robot_model.h"
#include "core/scene_generator.h"
#include "pipeline/planning_query.h"
#include "plugins/optimizers/penalty_terms.h"
#include "tests/factory/presets.h"

namespace morphplan {
namespace {

TEST(PenaltyFunction, SmoothedL1IsC1AtEpsilonAndLinearAbove) {
  const double eps = 1e-2;
  double v1, s1, v2, s2;
  penaltyFunction(PenaltyKind::SmoothedL1, eps, eps - 1e-9, v1, s1);
  penaltyFunction(PenaltyKind::SmoothedL1, eps, eps + 1e-9, v2, s2);
  EXPECT_NEAR(v1, v2, 1e-8);
  EXPECT_NEAR(s1, s2, 1e-6);
  penaltyFunction(PenaltyKind::SmoothedL1, eps, 1.0, v1, s1);
  EXPECT_NEAR(v1, 1.0 - 0.5 * eps, 1e-12);
  EXPECT_EQ(s1, 1.0);
  penaltyFunction(PenaltyKind::Cubic, eps, 0.5, v1, s1);
  EXPECT_NEAR(v1, 0.125, 1e-12);
  EXPECT_NEAR(s1, 0.75, 1e-12);
  penaltyFunction(PenaltyKind::Cubic, eps, -0.5, v1, s1);
  EXPECT_EQ(v1, 0.0);
  EXPECT_EQ(s1, 0.0);
}

struct Terms {
  PenaltyWeights only(const std::string& term) const {
    PenaltyWeights w;
    w.velocity = term == "vel" ? 1e3 : 0.0;
    w.acceleration = term == "acc" ? 1e3 : 0.0;
    w.radiusRate = term == "rate" ? 1e3 : 0.0;
    w.radiusAcc = term == "racc" ? 1e3 : 0.0;
    w.radiusRange = term == "range" ? 1e3 : 0.0;
    w.safety = term == "safety" ? 1e3 : 0.0;
    w.bounds = term == "bounds" ? 1e3 : 0.0;
    w.sorr = 0.0;
    return w;
  }
};

void checkTerm(SamplePenalty pen, const FlatState& s, const std::string& term) {
  pen.weights = Terms().only(term);
  FlatState g{Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero()};
  const double value = pen.evaluate(s, g);
  ASSERT_GT(value, 0.0) << term << " inactive at the test state";
  const double h = 1e-7;
  for (int block = 0; block < 3; ++block)
    for (int k = 0; k < 4; ++k) {
      FlatState p = s, m = s,
                dummy{Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero()};
      Eigen::Vector4d* vp = block == 0 ? &p.pos : block == 1 ? &p.vel : &p.acc;
      Eigen::Vector4d* vm = block == 0 ? &m.pos : block == 1 ? &m.vel : &m.acc;
      (*vp)(k) += h;
      (*vm)(k) -= h;
      const double fd = (pen.evaluate(p, dummy) - pen.evaluate(m, dummy)) / (2 * h);
      const double an = (block == 0 ? g.pos : block == 1 ? g.vel : g.acc)(k);
      EXPECT_NEAR(an, fd, 1e-5 * (1.0 + std::abs(fd))) << term << " block " << block << " component " << k;
    }
}

TEST(SamplePenalty, EachDynamicAndRadiusTermGradient) {
  SamplePenalty pen;
  pen.rMin = 0.131;
  pen.rMax = 0.211;
  FlatState s;
  s.pos << 1.0, 2.0, 1.0, 0.215;
  s.vel << 1.8, 0.9, -0.3, 0.35;
  s.acc << 2.5, -1.8, 0.6, -1.2;
  for (PenaltyKind kind : {PenaltyKind::SmoothedL1, PenaltyKind::Cubic}) {
    pen.kind = kind;
    for (const char* term : {"vel", "acc", "rate", "racc", "range"}) checkTerm(pen, s, term);
  }
  s.pos(3) = 0.125;  // below r_min
  checkTerm(pen, s, "range");
}

TEST(SamplePenalty, BoundsTermGradient) {
  SamplePenalty pen;
  pen.bounds.min = Eigen::Vector3d(0, 0, 0);
  pen.bounds.max = Eigen::Vector3d(10, 5, 3);
  pen.boundsMargin = 0.3;
  FlatState s;
  s.pos << 9.85, 0.1, 2.9, 0.2;
  s.vel.setZero();
  s.acc.setZero();
  checkTerm(pen, s, "bounds");
}

// A 16 m x 5 m narrow-gap field with two walls (seed 7), and its planning problem with or
// without the payload in the collision model.
ScenePtr twoWallScene() {
  return std::make_shared<Scene>(generateScene("narrow_gaps", 7, test::smallPresetOptions("narrow_gaps")));
}

PlanningProblem twoWallProblem(const ScenePtr& scene, bool payload) {
  PipelineConfig cfg;
  cfg.path = "test";
  cfg.usePayload = payload;
  return makePlanningProblem(scene, test::testRobot(), cfg);
}

TEST(SamplePenalty, SafetyTermGradientThroughAttitude) {
  const ScenePtr scene = twoWallScene();
  for (bool payload : {false, true}) {
    const PlanningProblem problem = twoWallProblem(scene, payload);
    SamplePenalty pen;
    pen.clearance = problem.collision.clearance.get();
    pen.margin = 0.1;
    pen.yaw = 0.3;
    // Walk towards the first wall until the body points come within the margin.
    const Eigen::Vector3d dir = (problem.goalPosition - problem.startPosition).normalized();
    int tested = 0;
    for (double d = 0.5; d < 14.0 && tested < 3; d += 0.037) {
      FlatState s;
      s.pos << problem.startPosition + d * dir, 0.18;
      s.vel << 1.0, 0.2, 0.0, 0.0;
      s.acc << 1.5, -0.7, 0.4, 0.0;
      Eigen::Vector3d dP = Eigen::Vector3d::Zero(), dA = Eigen::Vector3d::Zero();
      double dR = 0.0;
      pen.weights.safety = 1e3;
      const double v = pen.safetyTerm(s.pos.head<3>(), s.pos(3), s.acc.head<3>(), dP, dR, dA);
      const double centre = pen.clearance->field().distance(s.pos.head<3>());
      if (v <= 0.0 || centre < 0.02) continue;  // skip inside obstacles, where the field kinks
      checkTerm(pen, s, "safety");
      ++tested;
    }
    EXPECT_GT(tested, 0) << "payload " << payload;
  }
}

// The safety term skips body points whose violation is provably <= 0 (field Lipschitz bound
// from a nearby queried point): it must give exactly what the plain sum over every point gives
// (ShapeClearance::penaltySum), value and gradients, near walls, pillars and inside obstacles,
// with and without payload.
TEST(SamplePenalty, SafetyTermPointSkipMatchesTheFullPointSum) {
  const ScenePtr scene = twoWallScene();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (bool payload : {false, true}) {
    const PlanningProblem problem = twoWallProblem(scene, payload);
    SamplePenalty pen;
    pen.clearance = problem.collision.clearance.get();
    pen.weights.safety = 1e5;
    const Bounds& b = scene->bounds;
    int violating = 0, compared = 0;
    for (int k = 0; k < 4000; ++k) {
      Eigen::Vector3d p, a;
      for (int i = 0; i < 3; ++i) p(i) = b.min(i) + u(rng) * (b.max(i) - b.min(i));
      a << 4.0 * u(rng) - 2.0, 4.0 * u(rng) - 2.0, 2.0 * u(rng) - 1.0;
      const double r = 0.131 + 0.08 * u(rng);
      pen.margin = 0.02 + 0.1 * u(rng);
      Eigen::Vector3d dP = Eigen::Vector3d::Zero(), dA = Eigen::Vector3d::Zero();
      double dR = 0.0;
      bool queried = false;
      const double v = pen.safetyTerm(p, r, a, dP, dR, dA, &queried);
      if (!queried) {
        EXPECT_EQ(v, 0.0);
        continue;
      }
      const Eigen::Matrix3d R = attitudeFromAcceleration(a, pen.yaw);
      Eigen::Vector3d gP = Eigen::Vector3d::Zero();
      double gR = 0.0;
      Eigen::Matrix3d gRot = Eigen::Matrix3d::Zero();
      const PenaltyKind kind = pen.kind;
      const double eps = pen.epsilonSafety;
      const double ref = pen.clearance->penaltySum(
          p, r, R, pen.margin, [&](double x, double& f, double& df) { penaltyFunction(kind, eps, x, f, df); },
          gP, gR, gRot);
      ++compared;
      const double w = pen.weights.safety;
      ASSERT_NEAR(v, w * ref, 1e-9 * (1.0 + w * ref)) << "payload " << payload << " sample " << k;
      if (ref == 0.0) {
        EXPECT_TRUE(dP.isZero(0.0) && dA.isZero(0.0) && dR == 0.0);
        continue;
      }
      ++violating;
      EXPECT_LE((dP - w * gP).norm(), 1e-9 * (1.0 + w * gP.norm()));
      EXPECT_NEAR(dR, w * gR, 1e-9 * (1.0 + std::abs(w * gR)));
      const Eigen::Vector3d dARef = attitudeGradientToAcceleration(a, pen.yaw, w * gRot);
      EXPECT_LE((dA - dARef).norm(), 1e-9 * (1.0 + dARef.norm()));
    }
    EXPECT_GT(compared, 200) << "payload " << payload;
    EXPECT_GT(violating, 50) << "payload " << payload;
    EXPECT_LT(violating, compared) << "payload " << payload;
  }
}

// evaluate() reports a sample as inactive only when it added nothing.
TEST(SamplePenalty, InactiveSamplesAddNothing) {
  SamplePenalty pen;
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.5);
  int active = 0, inactive = 0;
  for (int k = 0; k < 2000; ++k) {
    FlatState s, g;
    s.pos << n(rng), n(rng), n(rng), 0.17 + 0.03 * n(rng);
    s.vel << n(rng), n(rng), n(rng), 0.2 * n(rng);
    s.acc << 2.0 * n(rng), 2.0 * n(rng), 2.0 * n(rng), 0.6 * n(rng);
    g.pos.setZero();
    g.vel.setZero();
    g.acc.setZero();
    bool isActive = true;
    const double v = pen.evaluate(s, g, nullptr, &isActive);
    const bool added = v != 0.0 || !g.pos.isZero(0.0) || !g.vel.isZero(0.0) || !g.acc.isZero(0.0);
    EXPECT_EQ(isActive, added) << k;
    (isActive ? active : inactive)++;
  }
  EXPECT_GT(active, 100);
  EXPECT_GT(inactive, 20);
}

}  // namespace
}  // namespace morphplan
