#pragma once
// Shared by the stitching tests: committed trajectories planned by the real pipeline on the
// hand-built scenes, and the relative jump of a stitched start.
#include <algorithm>
#include <cmath>

#include "pipeline/builtin_plugins.h"
#include "pipeline/plan_pipeline.h"
#include "pipeline/planning_query.h"
#include "pipeline/stitching.h"
#include "tests/factory/built_scenes.h"
#include "tests/factory/presets.h"
#include "tests/factory/problems.h"

namespace morphplan::test {

/** Largest relative jump between two stitch states over p, v, a, j, r, rDot: each quantity's
 *  difference over max(1, its magnitude). Independent of stitchDiscontinuity (which it tests). */
inline double relativeJump(const StitchState& a, const StitchState& b) {
  auto rel = [](double d, double m) { return d / std::max(1.0, m); };
  return std::max({rel((a.p - b.p).norm(), a.p.norm()), rel((a.v - b.v).norm(), a.v.norm()),
                   rel((a.a - b.a).norm(), a.a.norm()), rel((a.j - b.j).norm(), a.j.norm()),
                   rel(std::abs(a.r - b.r), std::abs(a.r)),
                   rel(std::abs(a.rDot - b.rDot), std::abs(a.rDot))});
}

/** The shipped shape-adaptive pipeline. */
inline const PipelineConfig& shapeAdaptive() {
  static const PipelineConfig pipeline = shippedPipeline("shape_adaptive.yaml");
  return pipeline;
}

/** The pipeline's query on `scene` from start to goal with the test robot (models built). */
inline PlanningProblem problemOn(const ScenePtr& scene, const Eigen::Vector3d& start,
                                 const Eigen::Vector3d& goal, std::uint64_t seed = 1) {
  QueryOverrides o;
  o.start = start;
  o.goal = goal;
  o.seed = seed;
  return makePlanningProblem(scene, testRobot(), shapeAdaptive(), o);
}

/** The whole plan pipeline (front-end, optimizer, exact verification) on a prepared problem. */
inline PlanRunResult plan(const PlanningProblem& problem) {
  static const PluginRegistry registry = makeBuiltinRegistry();
  return runPlanPipeline(problem, shapeAdaptive(), registry);
}

}  // namespace morphplan::test
