#include "pipeline/attempt_repair.h"

#include <algorithm>
#include <limits>

namespace morphplan {
namespace {

// The radius the optimizer will give a waypoint at the front-end radius r.
double attemptRadius(const PlanningProblem& problem, double r) {
  const double lo = problem.lowerRadius(), hi = problem.upperRadius();
  return problem.radiusMode == RadiusMode::Adaptive ? std::clamp(r, lo, hi) : lo;
}

bool collisionFree(const PlanningProblem& problem, const PathPin& pin) {
  const FclCollisionChecker* checker = problem.collision.checker.get();
  if (!checker) return true;
  BodyPose pose;
  pose.position = pin.position;
  pose.radius = pin.radius;
  return !checker->inCollision(pose);
}

}  // namespace

std::optional<PathPin> pinForCollision(const PlanningProblem& problem, const FrontEndResult& frontEnd,
                                       const VerificationResult& failure) {
  const auto& w = frontEnd.waypoints;
  if (w.size() < 2 || (failure.failedCheck != "collision" && failure.failedCheck != "payload_collision"))
    return std::nullopt;
  const Eigen::Vector3d q = failure.position;
  PathPin nearest;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const Eigen::Vector3d d = w[i + 1].p - w[i].p;
    const double len2 = d.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((q - w[i].p).dot(d) / len2, 0.0, 1.0) : 0.0;
    const Eigen::Vector3d p = w[i].p + u * d;
    if ((p - q).norm() >= best) continue;
    best = (p - q).norm();
    nearest.position = p;
    nearest.radius = attemptRadius(problem, w[i].r + u * (w[i + 1].r - w[i].r));
  }
  if (collisionFree(problem, nearest)) return nearest;
  // The polyline between waypoints is not the front-end's own motion; its waypoints are.
  std::vector<std::size_t> order(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return (w[a].p - q).norm() < (w[b].p - q).norm(); });
  // The ten nearest at most: a pin far from the contact repairs nothing there.
  if (order.size() > 10) order.resize(10);
  for (std::size_t i : order) {
    if (i == 0 || i + 1 == w.size()) continue;
    const PathPin pin{w[i].p, attemptRadius(problem, w[i].r)};
    if (collisionFree(problem, pin)) return pin;
  }
  return std::nullopt;
}

bool addPin(std::vector<PathPin>& pins, const PathPin& pin, double minSpacing) {
  for (const PathPin& p : pins)
    if ((p.position - pin.position).norm() < minSpacing) return false;
  pins.push_back(pin);
  return true;
}

}  // namespace morphplan
