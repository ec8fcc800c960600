#include "pipeline/obstacle_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <utility>

namespace morphplan {

namespace {

using Points = std::vector<Eigen::Vector3d>;

// Groups points by single linkage at `distance` (deterministic: clusters in order of their
// first point).
std::vector<Points> clusters(const Points& points, double distance) {
  std::vector<int> parent(points.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const double d2 = distance * distance;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j)
      if ((points[i] - points[j]).squaredNorm() <= d2)
        parent[root(static_cast<int>(j))] = root(static_cast<int>(i));
  std::map<int, std::size_t> slot;
  std::vector<Points> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int r = root(static_cast<int>(i));
    const auto [it, fresh] = slot.emplace(r, out.size());
    if (fresh) out.emplace_back();
    out[it->second].push_back(points[i]);
  }
  return out;
}

// The shape grown by `inflation` on every side.
DynamicObstacle inflated(DynamicObstacle shape, double inflation) {
  shape.radius += inflation;
  shape.height += 2.0 * inflation;
  shape.size.array() += 2.0 * inflation;
  return shape;
}

// The centre offset e measured in the shape's own containment metric: the shape grown by d
// contains the same shape displaced by e exactly when this is <= d.
double containmentMetric(const DynamicObstacle& shape, const Eigen::Vector3d& e) {
  switch (shape.shape) {
    case DynamicObstacle::Shape::Sphere: return e.norm();
    case DynamicObstacle::Shape::Cylinder: return std::max(e.head<2>().norm(), std::abs(e.z()));
    case DynamicObstacle::Shape::Box: return e.cwiseAbs().maxCoeff();
  }
  return e.norm();
}

// Whether point p (relative to the shape's centre) is inside the shape.
bool inside(const DynamicObstacle& shape, const Eigen::Vector3d& p) {
  switch (shape.shape) {
    case DynamicObstacle::Shape::Sphere: return p.norm() <= shape.radius;
    case DynamicObstacle::Shape::Cylinder:
      return p.head<2>().norm() <= shape.radius && std::abs(p.z()) <= 0.5 * shape.height;
    case DynamicObstacle::Shape::Box: return (p.cwiseAbs().array() <= 0.5 * shape.size.array()).all();
  }
  return false;
}

}  // namespace

DynamicObstacle ObstacleTrackerConfig::defaultUnlabelledShape() {
  DynamicObstacle s;
  s.shape = DynamicObstacle::Shape::Sphere;
  s.radius = 0.3;
  return s;
}

ObstacleTracker::ObstacleTracker(ObstacleTrackerConfig config) : config_(std::move(config)) {}

void ObstacleTracker::setTruth(std::vector<DynamicObstacle> truth) {
  truth_ = std::move(truth);
}

Eigen::Vector3d ObstacleTracker::centreEstimate(const Points& returns, const Eigen::Vector3d& origin,
                                                const DynamicObstacle& shape) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : returns) centroid += p;
  centroid /= static_cast<double>(std::max<std::size_t>(returns.size(), 1));
  const Eigen::Vector3d ray = centroid - origin;
  if (!(ray.norm() > 0.0)) return centroid;
  const Eigen::Vector3d u = ray.normalized();
  switch (shape.shape) {
    case DynamicObstacle::Shape::Sphere: return centroid + (2.0 / 3.0) * shape.radius * u;
    case DynamicObstacle::Shape::Cylinder: {
      const Eigen::Vector2d h = ray.head<2>();
      if (!(h.norm() > 0.0))
        return centroid - std::copysign(0.5 * shape.height, ray.z()) * Eigen::Vector3d::UnitZ();
      Eigen::Vector3d c = centroid;
      c.head<2>() += (M_PI / 4.0) * shape.radius * h.normalized();
      return c;
    }
    case DynamicObstacle::Shape::Box: {
      Eigen::Index k = 0;
      u.cwiseAbs().maxCoeff(&k);
      Eigen::Vector3d c = centroid;
      c[k] += std::copysign(0.5 * shape.size[k], u[k]);
      return c;
    }
  }
  return centroid;
}

const DynamicObstacle& ObstacleTracker::shapeFor(int label) const {
  if (label >= 0 && static_cast<std::size_t>(label) < config_.shapes.size()) return config_.shapes[label];
  return config_.unlabelledShape;
}

std::vector<ObstacleTracker::Detection> ObstacleTracker::detect(const RangeScan& scan) const {
  std::map<int, Points> byLabel;
  Points unlabelled;
  for (const auto& r : scan.movingHits)
    (r.obstacle >= 0 ? byLabel[r.obstacle] : unlabelled).push_back(r.point);
  std::vector<Detection> out;
  for (const auto& [label, points] : byLabel)
    out.push_back({label, centreEstimate(points, scan.origin, shapeFor(label))});
  for (const Points& c : clusters(unlabelled, config_.clusterDistanceM))
    out.push_back({-1, centreEstimate(c, scan.origin, config_.unlabelledShape)});
  return out;
}

double ObstacleTracker::inflationAfter(const ObstacleTrack& track, double dtS) const {
  const double dt = std::max(dtS, 0.0);
  double spread = config_.inflationSigmas * track.filter.positionStdAfter(dt);
  if (std::isfinite(config_.maxObstacleSpeedMps))
    spread = std::min(spread, config_.inflationSigmas * track.filter.positionStdAfter(0.0) +
                                  (config_.maxObstacleSpeedMps + track.filter.velocity().norm()) * dt);
  return config_.marginM + spread + config_.inflationGrowthMps * dt;
}

int ObstacleTracker::nearestTrack(const Eigen::Vector3d& centre, double timeS,
                                  const std::vector<bool>& taken) const {
  int best = -1;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    if (taken[i]) continue;
    const ConstantVelocityFilter& f = tracks_[i].filter;
    const double dt = timeS - f.timeS();
    const double d = (f.position() + dt * f.velocity() - centre).norm();
    if (d <= config_.gateM + config_.gateSigmas * f.positionStdAfter(dt) && d < bestDistance) {
      best = static_cast<int>(i);
      bestDistance = d;
    }
  }
  return best;
}

void ObstacleTracker::associate(const std::vector<Detection>& detections, double timeS) {
  std::vector<bool> taken(tracks_.size(), false);
  std::vector<Detection> fresh;
  for (const Detection& d : detections) {
    int index = -1;
    if (d.label >= 0)  // the labelled case: the track that carries the label
      for (std::size_t i = 0; i < tracks_.size() && index < 0; ++i)
        if (!taken[i] && tracks_[i].label == d.label) index = static_cast<int>(i);
    // A relabelled or unlabelled detection: the nearest predicted centre, unless that track's
    // label is another one still in use.
    if (index < 0) index = nearestTrack(d.centre, timeS, taken);
    if (index < 0) {
      // An unlabelled fragment of an obstacle already matched this scan (dropout split its
      // returns) is not a new obstacle.
      const bool fragment =
          d.label < 0 && nearestTrack(d.centre, timeS, std::vector<bool>(tracks_.size(), false)) >= 0;
      if (!fragment) fresh.push_back(d);
      continue;
    }
    ObstacleTrack& t = tracks_[static_cast<std::size_t>(index)];
    taken[static_cast<std::size_t>(index)] = true;
    reflectAtFaces(t, timeS);
    t.filter.update(d.centre, timeS);
    ++t.observations;
    if (d.label >= 0 && d.label != t.label) {
      t.label = d.label;
      t.shape = shapeFor(d.label);
    }
  }
  for (const Detection& d : fresh)
    tracks_.push_back(
        {nextId_++, d.label, shapeFor(d.label), ConstantVelocityFilter(d.centre, timeS, config_.noise), 1});
}

void ObstacleTracker::centreBox(const DynamicObstacle& shape, Eigen::Vector3d& lo,
                                Eigen::Vector3d& hi) const {
  Eigen::Vector3d half = Eigen::Vector3d::Constant(shape.radius);
  if (shape.shape == DynamicObstacle::Shape::Box) half = 0.5 * shape.size;
  if (shape.shape == DynamicObstacle::Shape::Cylinder) half.z() = 0.5 * shape.height;
  lo = config_.bounds->min + half;
  hi = config_.bounds->max - half;
  constexpr double kFar = 1e6;
  for (int k = 0; k < 3; ++k)
    if (!(hi[k] > lo[k])) lo[k] = -kFar, hi[k] = kFar;
}

void ObstacleTracker::reflectAtFaces(ObstacleTrack& track, double timeS) const {
  if (!config_.bounds) return;
  Eigen::Vector3d lo, hi;
  centreBox(track.shape, lo, hi);
  // Without this the filter keeps the old velocity after a bounce and needs several scans to
  // turn round, while its predictions run on through the wall.
  track.filter.predictTo(timeS);
  const Eigen::Vector3d p = track.filter.position(), v = track.filter.velocity();
  for (int k = 0; k < 3; ++k) {
    if (p[k] > hi[k] && v[k] > 0.0) track.filter.mirror(k, hi[k]);
    if (p[k] < lo[k] && v[k] < 0.0) track.filter.mirror(k, lo[k]);
  }
}

void ObstacleTracker::score(double timeS) {
  for (const Prediction& p : predictions_) {
    if (truth_.empty() || !(p.fromS < timeS) || timeS > p.untilS) continue;
    const Eigen::Vector3d predicted = p.obstacle.centreAt(timeS);
    const DynamicObstacle* truth = nullptr;
    if (p.label >= 0 && static_cast<std::size_t>(p.label) < truth_.size()) {
      truth = &truth_[static_cast<std::size_t>(p.label)];
    } else {
      double best = std::numeric_limits<double>::infinity();
      for (const DynamicObstacle& o : truth_) {
        const double d = (o.centreAt(timeS) - predicted).norm();
        if (d < best) best = d, truth = &o;
      }
    }
    const Eigen::Vector3d e = truth->centreAt(timeS) - predicted;
    errors_.add(e.norm(), containmentMetric(p.obstacle, e) > p.inflationM, !inside(p.obstacle, e));
  }
  // Predictions whose horizon has passed can never be scored again.
  predictions_.erase(std::remove_if(predictions_.begin(), predictions_.end(),
                                    [&](const Prediction& p) { return p.untilS < timeS; }),
                     predictions_.end());
}

void ObstacleTracker::update(const RangeScan& scan, double timeS) {
  score(timeS);
  if (!scan.blind) associate(detect(scan), timeS);
  tracks_.erase(
      std::remove_if(tracks_.begin(), tracks_.end(),
                     [&](const ObstacleTrack& t) { return timeS - t.filter.timeS() > config_.dropAfterS; }),
      tracks_.end());
}

std::vector<DynamicObstacle> ObstacleTracker::predict(double fromS, double horizonS, bool keep) {
  std::vector<DynamicObstacle> out;
  out.reserve(tracks_.size());
  const double untilS = fromS + std::max(horizonS, 0.0);
  for (const ObstacleTrack& t : tracks_) {
    const double inflation = inflationAfter(t, untilS - t.filter.timeS());
    DynamicObstacle o = inflated(t.shape, inflation);
    o.name = "track_" + std::to_string(t.id);
    o.motion = ObstacleMotion{};
    o.motion.kind = ObstacleMotion::Kind::ConstantVelocity;
    o.motion.velocity = t.filter.velocity();
    o.motion.start = t.filter.position() - t.filter.timeS() * o.motion.velocity;  // centre at t = 0
    if (config_.bounds) {
      // The same line folded into the centre box: Bounce folds start + velocity t, so the
      // unfolded start at t = 0 gives the filter's centre at its own time.
      o.motion.kind = ObstacleMotion::Kind::Bounce;
      centreBox(t.shape, o.motion.boxMin, o.motion.boxMax);
    }
    if (keep) predictions_.push_back({t.label, fromS, untilS, inflation, o});
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace morphplan
