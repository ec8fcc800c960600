#include "pipeline/truth_monitor.h"

#include <algorithm>
#include <utility>

#include "core/errors.h"

namespace morphplan {

namespace {

constexpr double kFieldMaxDistanceM = 2.0;

BodyShape bodyShape(const RobotModel& robot, const std::optional<Payload>& payload) {
  BodyShape shape;
  shape.height = robot.height();
  shape.payload = payload;
  return shape;
}

// Cap rings: the flat faces of the cylinder too, so a ledge under the body is seen.
BodySampling truthSampling() {
  BodySampling s;
  s.capRings = 2;
  return s;
}

}  // namespace

TruthMonitor::TruthMonitor(ScenePtr truth, RobotModelPtr robot, std::optional<Payload> payload)
    : truth_(std::move(truth)), robot_(std::move(robot)) {
  if (!truth_ || !truth_->octree) throw InputError("truth monitor", "needs a loaded true scene");
  if (!robot_) throw InputError("truth monitor", "needs a robot model");
  const BodyShape shape = bodyShape(*robot_, payload);
  checker_ = std::make_unique<FclCollisionChecker>(*truth_, shape);
  clearance_ = std::make_unique<ShapeClearance>(DistanceField::fromScene(*truth_, kFieldMaxDistanceM), shape,
                                                truthSampling());
  clearance_->setSkipMargin(std::numeric_limits<double>::infinity());  // every point, every time
}

double TruthMonitor::clearance(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, double radius) const {
  return clearance_->evaluate(p, radius, q.normalized().toRotationMatrix()).clearance;
}

std::optional<TruthCollision> TruthMonitor::check(double timeS, const Eigen::Vector3d& p,
                                                  const Eigen::Quaterniond& q, double radius) {
  ++checked_;
  BodyPose pose;
  pose.position = p;
  pose.radius = radius;
  pose.rotation = q.normalized().toRotationMatrix();
  const bool hit = checker_->inCollision(pose);
  double d = clearance_->evaluate(p, radius, pose.rotation).clearance;
  if (hit) d = std::min(d, 0.0);
  minClearance_ = std::min(minClearance_, d);
  if (!hit) return std::nullopt;
  ++colliding_;
  TruthCollision c;
  c.timeS = timeS;
  c.position = p;
  c.radius = radius;
  c.payload = checker_->payloadInCollision(pose);
  return c;
}

}  // namespace morphplan
