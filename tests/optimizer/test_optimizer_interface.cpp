// The TrajectoryOptimizer queries the pipeline uses instead of re-reading the optimizer's YAML:
// objectiveWeights() (the metric weights) and withPenaltiesRaised() (the retry), for the
// built-in MINCO optimizer and, through the plan pipeline, for a third-party one.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "core/robot_model.h"
#include "pipeline/plan_pipeline.h"
#include "plugins/optimizers/shape_adaptive_optimizer.h"
#include "tests/factory/presets.h"
#include "tests/factory/problems.h"

namespace morphplan {
namespace {

ShapeAdaptiveOptimizer shippedOptimizer(const PipelineConfig& cfg) {
  return ShapeAdaptiveOptimizer(ShapeAdaptiveOptions::fromParams(Params(cfg.optimizer.params, "optimizer")));
}

/** A straight warm start through the walls: every constraint penalty is active. */
FrontEndResult straightThroughWalls(const PlanningProblem& p) {
  FrontEndResult fe;
  fe.status = PlanStatus::Success;
  fe.frontend = "test";
  for (int i = 0; i <= 6; ++i) {
    Waypoint w;
    const double u = i / 6.0;
    w.t = 3.0 * u;  // far too fast for max_vel: the dynamics penalty is active too
    w.p = (1 - u) * p.startPosition + u * p.goalPosition;
    w.r = 0.211;
    fe.waypoints.push_back(w);
  }
  return fe;
}

TEST(OptimizerInterface, RaisedCopyMultipliesEveryPenaltyAndNothingElse) {
  const PipelineConfig cfg = test::shippedPipeline("shape_adaptive.yaml");
  const PlanningProblem problem =
      makePlanningProblem(test::presetScene("narrow_gaps"), RobotModel::loadDefault(), cfg);
  const ShapeAdaptiveOptimizer base = shippedOptimizer(cfg);
  const double factor = 7.0;
  const TrajectoryOptimizerPtr raisedPtr = base.withPenaltiesRaised(factor);
  const auto* raised = dynamic_cast<const ShapeAdaptiveOptimizer*>(raisedPtr.get());
  ASSERT_NE(raised, nullptr) << "the copy must be the same optimizer";
  EXPECT_DOUBLE_EQ(base.options().penaltyScale, 1.0) << "raising must leave the original alone";
  EXPECT_DOUBLE_EQ(raised->options().penaltyScale, factor * base.options().penaltyScale);

  const FrontEndResult warm = straightThroughWalls(problem);
  Eigen::VectorXd x0, x0Raised;
  MincoObjective j0 = makeObjective(problem, base.options(), warm, x0);
  MincoObjective j1 = makeObjective(problem, raised->options(), warm, x0Raised);
  ASSERT_EQ(x0, x0Raised) << "the warm start must not depend on the weights";
  ObjectiveBreakdown b0, b1;
  j0.evaluate(x0.data(), nullptr, &b0);
  j1.evaluate(x0.data(), nullptr, &b1);
  ASSERT_GT(b0.samples.safety, 0.0) << "the warm start must collide for the test to mean anything";
  ASSERT_GT(b0.samples.dynamics, 0.0) << "the warm start must be too fast for the test to mean anything";
  EXPECT_NEAR(b1.samples.safety, factor * b0.samples.safety, 1e-9 * b1.samples.safety);
  EXPECT_NEAR(b1.samples.dynamics, factor * b0.samples.dynamics, 1e-9 * b1.samples.dynamics);
  EXPECT_NEAR(b1.samples.bounds, factor * b0.samples.bounds, 1e-9 * (1.0 + b1.samples.bounds));
  // The objective's own terms (energy, time, SORR) are not constraint penalties.
  EXPECT_DOUBLE_EQ(b1.samples.sorr, b0.samples.sorr);
  EXPECT_DOUBLE_EQ(b1.positionEnergy, b0.positionEnergy);
  EXPECT_DOUBLE_EQ(b1.timeCost, b0.timeCost);
  EXPECT_DOUBLE_EQ(raised->objectiveWeights().sorrWeight, base.objectiveWeights().sorrWeight);
  EXPECT_THROW(base.withPenaltiesRaised(0.0), std::invalid_argument);
}

TEST(OptimizerInterface, ObjectiveWeightsAreTheConfiguredOnes) {
  YAML::Node params = YAML::Load("{sorr_weight: 5.5, time_weight: 2.0, yaw: 0.3}");
  const ShapeAdaptiveOptimizer optimizer(ShapeAdaptiveOptions::fromParams(Params(params, "optimizer")));
  const ObjectiveWeights w = optimizer.objectiveWeights();
  EXPECT_DOUBLE_EQ(w.sorrWeight, 5.5);
  EXPECT_DOUBLE_EQ(w.timeWeight, 2.0);
  EXPECT_DOUBLE_EQ(w.yaw, 0.3);
}

/** A third-party optimizer that never succeeds and logs the penalty scale of every run. */
class FailingOptimizer : public TrajectoryOptimizer {
 public:
  FailingOptimizer(std::shared_ptr<std::vector<double>> runs, bool canRaise, double scale = 1.0)
      : runs_(std::move(runs)), canRaise_(canRaise), scale_(scale) {}
  OptimizerResult optimize(const PlanningProblem&, const FrontEndResult&) override {
    runs_->push_back(scale_);
    OptimizerResult r;
    r.status = PlanStatus::OptimizerFailed;
    r.message = "always fails";
    return r;
  }
  TrajectoryOptimizerPtr withPenaltiesRaised(double factor) const override {
    if (!canRaise_) return TrajectoryOptimizer::withPenaltiesRaised(factor);
    return std::make_unique<FailingOptimizer>(runs_, true, scale_ * factor);
  }

 private:
  std::shared_ptr<std::vector<double>> runs_;
  bool canRaise_;
  double scale_;
};

/** A front-end that returns the straight segment start -> goal. */
class StraightFrontEnd : public FrontEnd {
 public:
  FrontEndResult plan(const PlanningProblem& p) override {
    FrontEndResult fe;
    fe.status = PlanStatus::Success;
    for (const Eigen::Vector3d& q : {p.startPosition, p.goalPosition}) {
      Waypoint w;
      w.p = q;
      fe.waypoints.push_back(w);
    }
    return fe;
  }
};

std::vector<double> retryScales(bool canRaise, const std::string& retryBlock) {
  auto runs = std::make_shared<std::vector<double>>();
  PluginRegistry registry;
  registry.addFrontEnd("straight", [](const Params&) { return std::make_unique<StraightFrontEnd>(); });
  registry.addOptimizer("failing", [runs, canRaise](const Params&) -> TrajectoryOptimizerPtr {
    return std::make_unique<FailingOptimizer>(runs, canRaise);
  });
  PipelineConfig cfg;
  cfg.frontend.type = "straight";
  cfg.optimizer.type = "failing";
  cfg.retry = RetryPolicy::fromParams(Params(YAML::Load(retryBlock), "retry"));
  PlanningProblem problem;
  problem.goalPosition = Eigen::Vector3d(1.0, 0.0, 0.0);
  const PlanRunResult run = runPlanPipeline(problem, cfg, registry);
  EXPECT_EQ(run.record.status, PlanStatus::OptimizerFailed);
  EXPECT_EQ(run.record.attempts, static_cast<int>(runs->size()));
  return *runs;
}

TEST(OptimizerInterface, PipelineRetriesThroughTheRaisedCopy) {
  EXPECT_EQ(retryScales(true, "{max_retries: 3, weight_factor: 4}"), (std::vector<double>{1, 4, 16, 64}));
  EXPECT_EQ(retryScales(true, "{max_retries: 0}"), (std::vector<double>{1}));
  // Without a stiffer variant and with no collision to widen the margin for, a retry would
  // repeat the first run: the pipeline stops.
  EXPECT_EQ(retryScales(false, "{max_retries: 3}"), (std::vector<double>{1}));
}

TEST(OptimizerInterface, DefaultsForAThirdPartyOptimizer) {
  auto runs = std::make_shared<std::vector<double>>();
  const FailingOptimizer plain(runs, false);
  const ObjectiveWeights w = plain.objectiveWeights();
  EXPECT_DOUBLE_EQ(w.sorrWeight, 3.0);
  EXPECT_DOUBLE_EQ(w.timeWeight, 1.0);
  EXPECT_DOUBLE_EQ(w.yaw, 0.0);
  EXPECT_EQ(plain.withPenaltiesRaised(10.0), nullptr);
}

}  // namespace
}  // namespace morphplan
