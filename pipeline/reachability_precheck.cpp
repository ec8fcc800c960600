#include "pipeline/reachability_precheck.h"

#include <octomap/OcTree.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace morphplan {
namespace {

/** How far the field's occupied voxels may reach beyond the exact checker's boxes: 0 when
 *  the field is at the octree's resolution (the same voxel grid), else a voxel diagonal. */
double occupancySlack(const Scene& scene, const DistanceField& field) {
  const double treeRes = scene.octree ? scene.octree->getResolution() : field.resolution();
  if (std::abs(treeRes - field.resolution()) <= 1e-9 * field.resolution()) return 0.0;
  return std::sqrt(3.0) * std::max(treeRes, field.resolution());
}

std::string radiusText(double r) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << r << " m";
  return s.str();
}

}  // namespace

ReachabilityResult checkProblemReachability(const PlanningProblem& problem, double radius) {
  const DistanceField& field = *problem.collision.field;
  ReachabilityOptions options;
  options.horizontalRadiusM = radius;
  options.occupancySlackM = occupancySlack(*problem.scene, field);
  return checkReachability(field, problem.scene->bounds, problem.startPosition, problem.goalPosition,
                           cylinderCentreClearance(radius, problem.robot->height()), options);
}

ReachabilityPrecheck runReachabilityPrecheck(const PlanningProblem& problem, double radiusTolerance) {
  ReachabilityPrecheck out;
  if (!problem.collision.field || !problem.scene || !problem.robot) return out;
  // The verifier accepts radii down to the mode's lower bound minus its tolerance.
  const double tol = std::max(0.0, radiusTolerance) + 1e-6;
  const double rMin = problem.robot->minRadius() - tol;
  const ReachabilityResult atMin = checkProblemReachability(problem, rMin);
  out.wallTimeS = atMin.wallTimeS;
  if (!atMin.reachable()) {
    out.reachable = false;
    out.message = "unreachable at r_min: " + atMin.message;
    return out;
  }
  const double rMode = problem.lowerRadius() - tol;
  if (rMode <= rMin + 1e-9) return out;
  const ReachabilityResult atMode = checkProblemReachability(problem, rMode);
  out.wallTimeS += atMode.wallTimeS;
  if (atMode.reachable()) return out;
  out.reachable = false;
  out.message = "the goal is reachable only by shrinking (use the adaptive mode): at the " +
                std::string(toString(problem.radiusMode)) + " radius " + radiusText(problem.lowerRadius()) +
                " " + atMode.message + ", while at r_min " + radiusText(problem.robot->minRadius()) +
                " start and goal are connected";
  return out;
}

}  // namespace morphplan
