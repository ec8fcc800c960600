#include "pipeline/attempt_repair.h"

#include <algorithm>
#include <cmath>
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

// Cubic Hermite point and radius between waypoints a and b at fraction u of h = b.t - a.t.
Eigen::Vector4d hermitePoint(const Waypoint& a, const Waypoint& b, double u) {
  const double h = b.t - a.t, u2 = u * u, u3 = u2 * u;
  Eigen::Vector4d qa, qb, va, vb;
  qa << a.p, a.r;
  qb << b.p, b.r;
  va << a.v, a.vr;
  vb << b.v, b.vr;
  return (2 * u3 - 3 * u2 + 1) * qa + (u3 - 2 * u2 + u) * h * va + (-2 * u3 + 3 * u2) * qb +
         (u3 - u2) * h * vb;
}

}  // namespace

std::vector<BodyPose> frontEndPathPoses(const PlanningProblem& problem, const FrontEndResult& frontEnd,
                                        double stepM) {
  const auto& w = frontEnd.waypoints;
  std::vector<BodyPose> poses;
  if (w.empty()) return poses;
  bool hermite = std::all_of(w.begin(), w.end(), [](const Waypoint& x) { return x.hasVelocity; });
  for (std::size_t i = 1; i < w.size(); ++i) hermite = hermite && w[i].t > w[i - 1].t;
  const double step = std::max(1e-3, stepM);
  auto add = [&](const Eigen::Vector4d& q) {
    BodyPose pose;
    pose.position = q.head<3>();
    pose.radius = attemptRadius(problem, q(3));
    poses.push_back(pose);
  };
  add((Eigen::Vector4d() << w[0].p, w[0].r).finished());
  for (std::size_t i = 1; i < w.size(); ++i) {
    const Waypoint &a = w[i - 1], &b = w[i];
    // A cubic's speed is bounded by the chord plus both end tangents (|q'| <= |dq| + h |v|
    // terms), so this count keeps every step below stepM.
    double reach = (b.p - a.p).norm() + std::abs(b.r - a.r);
    if (hermite) reach += (b.t - a.t) * (a.v.norm() + b.v.norm() + std::abs(a.vr) + std::abs(b.vr));
    const int n = std::max(1, static_cast<int>(std::ceil(reach / step)));
    for (int k = 1; k <= n; ++k) {
      const double u = static_cast<double>(k) / n;
      Eigen::Vector4d qa, qb;
      qa << a.p, a.r;
      qb << b.p, b.r;
      add(hermite ? hermitePoint(a, b, u) : Eigen::Vector4d((1.0 - u) * qa + u * qb));
    }
  }
  return poses;
}

std::optional<Eigen::Vector3d> frontEndPathContact(const PlanningProblem& problem,
                                                   const FrontEndResult& frontEnd, double stepM) {
  const FclCollisionChecker* checker = problem.collision.checker.get();
  if (!checker) return std::nullopt;
  const std::vector<BodyPose> poses = frontEndPathPoses(problem, frontEnd, stepM);
  const SweepCheckResult r = checker->checkSequence(poses);
  if (r.collisionFree) return std::nullopt;
  return poses[r.firstCollision].position;
}

PlanningProblem withRefinedBodyModel(const PlanningProblem& problem, int capRings) {
  PlanningProblem p = problem;
  if (problem.sampling.capRings >= capRings || !problem.collision.field) return p;
  p.sampling.capRings = capRings;
  BodyShape shape;
  if (problem.collision.clearance) shape = problem.collision.clearance->shape();
  p.collision.clearance = std::make_shared<ShapeClearance>(problem.collision.field, shape, p.sampling);
  return p;
}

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
