#include "sim/range_sensor.h"

#include <octomap/OcTree.h>

#include <cmath>
#include <cstring>
#include <random>
#include <utility>

#include "core/errors.h"
#include "sim/random.h"

namespace morphplan {

namespace {

constexpr double kDeg = M_PI / 180.0;

// Evenly spaced values from -half to +half, both ends included; 0 for a single value.
double spread(int i, int n, double half) {
  return n == 1 ? 0.0 : -half + 2.0 * half * static_cast<double>(i) / (n - 1);
}

// Pinhole camera: the grid lies on the image plane x = 1, edges at tan(fov / 2), so the outer
// rays make exactly half the field of view with the boresight in their own plane.
std::vector<Eigen::Vector3d> cameraRays(const RangeSensorConfig& c) {
  const double tx = std::tan(0.5 * c.horizontalFovDeg * kDeg), ty = std::tan(0.5 * c.verticalFovDeg * kDeg);
  std::vector<Eigen::Vector3d> rays;
  rays.reserve(static_cast<std::size_t>(c.columns) * c.rows);
  for (int row = 0; row < c.rows; ++row)
    for (int col = 0; col < c.columns; ++col)  // left (+y) to right, top (+z) to bottom
      rays.push_back(
          Eigen::Vector3d(1.0, -spread(col, c.columns, tx), -spread(row, c.rows, ty)).normalized());
  return rays;
}

// Lidar: beams over the elevation span, columns over the swept azimuth (a full revolution
// without its repeated end; a partial sweep with both edges).
std::vector<Eigen::Vector3d> lidarRays(const RangeSensorConfig& c) {
  const bool full = c.horizontalFovDeg >= 360.0;
  std::vector<Eigen::Vector3d> rays;
  rays.reserve(static_cast<std::size_t>(c.columns) * c.rows);
  for (int beam = 0; beam < c.rows; ++beam) {
    const double elevation = -spread(beam, c.rows, 0.5 * c.verticalFovDeg * kDeg);
    for (int col = 0; col < c.columns; ++col) {
      const double azimuth =
          full ? 2.0 * M_PI * col / c.columns : -spread(col, c.columns, 0.5 * c.horizontalFovDeg * kDeg);
      rays.emplace_back(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                        std::sin(elevation));
    }
  }
  return rays;
}

// The scan's own stream: the seed mixed with the bits of the scan time.
std::mt19937_64 scanStream(std::uint64_t seed, double timeS) {
  std::uint64_t bits = 0;
  static_assert(sizeof(bits) == sizeof(timeS), "double is 64 bits");
  std::memcpy(&bits, &timeS, sizeof(bits));
  return std::mt19937_64(splitmix(seed ^ splitmix(bits)));
}

double unitDraw(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

}  // namespace

std::vector<Eigen::Vector3d> rangeSensorRays(const RangeSensorConfig& config) {
  return config.kind == RangeSensorConfig::Kind::Lidar ? lidarRays(config) : cameraRays(config);
}

RangeSensor::RangeSensor(RangeSensorConfig config, std::shared_ptr<const octomap::OcTree> truth,
                         std::uint64_t seed)
    : config_(std::move(config)), truth_(std::move(truth)), seed_(seed) {
  if (!truth_) throw InputError(config_.name, "range sensor needs a true map");
  mount_ = Eigen::AngleAxisd(config_.mountPitchDeg * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix();
  directions_ = rangeSensorRays(config_);
}

void RangeSensor::addIntersector(RayIntersector intersector) {
  intersectors_.push_back(std::move(intersector));
}

void RangeSensor::addLabelledIntersector(LabelledRayIntersector intersector) {
  labelled_.push_back(std::move(intersector));
}

std::optional<double> RangeSensor::castOctree(const Eigen::Vector3d& origin,
                                              const Eigen::Vector3d& direction) const {
  const octomap::point3d o(static_cast<float>(origin.x()), static_cast<float>(origin.y()),
                           static_cast<float>(origin.z()));
  const octomap::point3d d(static_cast<float>(direction.x()), static_cast<float>(direction.y()),
                           static_cast<float>(direction.z()));
  // castRay stops where a voxel *centre* passes max range; a voxel whose face is within range can
  // have its centre up to a voxel diagonal beyond, so cast that much farther and cut below.
  const double reach = config_.maxRangeM + std::sqrt(3.0) * truth_->getResolution();
  octomap::point3d centre;
  if (!truth_->castRay(o, d, centre, /*ignoreUnknownCells=*/true, reach)) return std::nullopt;
  // A ray that starts inside an occupied voxel returns at range 0 (then dropped by min range);
  // getRayIntersection would give the voxel's far face instead.
  if (truth_->coordToKey(centre) == truth_->coordToKey(o)) return 0.0;
  // Otherwise the entry point into the hit voxel, on its face.
  octomap::point3d entry;
  if (!truth_->getRayIntersection(o, d, centre, entry)) return 0.0;
  const double range = (Eigen::Vector3d(entry.x(), entry.y(), entry.z()) - origin).norm();
  if (range > config_.maxRangeM) return std::nullopt;
  return range;
}

RangeScan RangeSensor::scan(const Eigen::Vector3d& bodyPosition, const Eigen::Quaterniond& bodyAttitude,
                            double timeS) const {
  const Eigen::Matrix3d R = bodyAttitude.normalized().toRotationMatrix();
  RangeScan out;
  out.timeS = timeS;
  out.origin = bodyPosition + R * config_.mountOffset;
  out.maxRangeM = config_.maxRangeM;
  if (config_.blindFromS && timeS >= *config_.blindFromS) {
    out.blind = true;
    return out;
  }
  // A diverged simulation has no pose to scan from: nothing is seen (and nothing carved).
  if (!out.origin.allFinite() || !R.allFinite()) return out;
  std::mt19937_64 rng = scanStream(seed_, timeS);
  const Eigen::Matrix3d toWorld = R * mount_;
  for (const Eigen::Vector3d& ray : directions_) {
    const Eigen::Vector3d dir = toWorld * ray;
    // Every ray takes the same draws, hit or not, so one ray's outcome never shifts another's.
    const bool dropped = unitDraw(rng) < config_.dropoutProbability;
    const double noise = config_.rangeNoiseStdM * standardGaussian(rng);
    if (dropped) continue;
    std::optional<double> range = castOctree(out.origin, dir);
    for (const RayIntersector& hit : intersectors_) {
      const std::optional<double> d = hit(out.origin, dir, config_.maxRangeM, timeS);
      if (d && *d <= config_.maxRangeM && (!range || *d < *range)) range = d;
    }
    int label = -1;
    bool labelled = false;  // the nearest hit is labelled geometry
    for (const LabelledRayIntersector& hit : labelled_) {
      const std::optional<LabelledRayHit> h = hit(out.origin, dir, config_.maxRangeM, timeS);
      if (h && h->rangeM <= config_.maxRangeM && (!range || h->rangeM < *range)) {
        range = h->rangeM;
        label = h->obstacle;
        labelled = true;
      }
    }
    if (!range) {
      out.freeEnds.push_back(out.origin + config_.maxRangeM * dir);
      continue;
    }
    const double measured = *range + noise;
    if (measured < config_.minRangeM || measured > config_.maxRangeM) continue;
    if (labelled)
      out.movingHits.push_back({out.origin + measured * dir, label});
    else
      out.hits.push_back(out.origin + measured * dir);
  }
  return out;
}

}  // namespace morphplan
