#pragma once
// A simulated range sensor: casts its ray pattern (sim/range_sensor_config.h) through the TRUE
// occupancy map with OctoMap's castRay (unknown space is free, rays stop at max range), then adds
// per-ray dropout and Gaussian range noise from a stream seeded by (seed, scan time), so the same
// seed, pose and time give the same scan whatever else was scanned before.
//
// Frames. Body: +x forward, +z up. The sensor looks along body +x pitched down by
// mount.pitch_deg (a rotation about body +y) from mount.offset_m. Camera rays go through a
// pinhole grid of columns x rows points whose outer rows and columns lie exactly on the edges of
// the field of view; lidar beams are spread evenly over the elevation span (edges included) and
// columns evenly over the swept azimuth (a full 360 deg revolution without repeating 0 = 360).
//
// A return's range is the distance to the entry point of the ray into the hit voxel (the voxel
// face, not its centre), plus noise. Returns nearer than min range, or pushed beyond max range by
// the noise, are dropped; a ray without a return within max range ends free at max range.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "sim/range_sensor_config.h"

namespace octomap {
class OcTree;
}

namespace morphplan {

/** One scan, in the world frame. */
struct RangeScan {
  /** Simulated time of the scan, s. */
  double timeS = 0.0;
  /** Sensor origin, world frame. */
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  /** Returns (the endpoint is occupied), world frame. */
  std::vector<Eigen::Vector3d> hits;
  /** Rays with no return within max range: endpoint at max range (free space only). */
  std::vector<Eigen::Vector3d> freeEnds;
  /** The sensor's max range, m (for insertPointCloud's maxrange). */
  double maxRangeM = 0.0;
  /** The blind fault is active: no data at all. */
  bool blind = false;

  /** A return on a moving obstacle (issue 17), kept out of `hits` so the map is not fed moving
   *  shapes as static walls. It stands for a perception front-end that segments moving returns
   *  and labels them by object (docs/FLIGHT.md, "Moving obstacles"). */
  struct MovingReturn {
    /** The return, world frame. */
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    /** The object's label (the index of the obstacle in the labelled intersector); -1 unlabelled. */
    int obstacle = -1;
  };
  /** Returns that hit labelled geometry (moving obstacles), in scan order. */
  std::vector<MovingReturn> movingHits;
};

/** Extra geometry a ray may hit besides the octree (issue 17's moving obstacles): returns the
 *  distance along the unit direction `direction` from `origin` to the first intersection within
 *  `maxRangeM` at time `timeS`, or nothing. */
using RayIntersector = std::function<std::optional<double>(
    const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double maxRangeM, double timeS)>;

/** A hit of labelled geometry: the distance along the ray and the object's label. */
struct LabelledRayHit {
  /** Distance from the ray origin, m. */
  double rangeM = 0.0;
  /** The object's label, reported as RangeScan::MovingReturn::obstacle. */
  int obstacle = -1;
};

/** Like RayIntersector, but its hits are labelled and land in RangeScan::movingHits. */
using LabelledRayIntersector = std::function<std::optional<LabelledRayHit>(
    const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double maxRangeM, double timeS)>;

/** Ray-casting range sensor over the true scene. Thread-compatible (const octree reads only). */
class RangeSensor {
 public:
  /** @param truth the true occupancy map (never null); @param seed seeds noise and dropout. */
  RangeSensor(RangeSensorConfig config, std::shared_ptr<const octomap::OcTree> truth, std::uint64_t seed);

  /** The settings. */
  const RangeSensorConfig& config() const { return config_; }
  /** Time between scans, 1 / rate_hz, s. */
  double periodS() const { return 1.0 / config_.rateHz; }
  /** Unit ray directions in the sensor frame (x = boresight), in scan order. */
  const std::vector<Eigen::Vector3d>& rayDirections() const { return directions_; }
  /** Rotation from the sensor frame to the body frame (the mount pitch). */
  const Eigen::Matrix3d& mountRotation() const { return mount_; }

  /** Adds geometry rays can hit besides the octree; the nearest hit of all wins. */
  void addIntersector(RayIntersector intersector);
  /** Adds labelled geometry (moving obstacles): where it is the nearest hit of all, the return
   *  goes to RangeScan::movingHits with its label instead of to `hits`. */
  void addLabelledIntersector(LabelledRayIntersector intersector);

  /** Scans from the body pose at simulated time `timeS`. From faults.blind_from_s on, the scan
   *  is blind (no hits, no free ends). */
  RangeScan scan(const Eigen::Vector3d& bodyPosition, const Eigen::Quaterniond& bodyAttitude,
                 double timeS) const;

 private:
  /** Distance to the first occupied voxel face along `direction`, if within max range. */
  std::optional<double> castOctree(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;

  RangeSensorConfig config_;
  std::shared_ptr<const octomap::OcTree> truth_;
  std::uint64_t seed_;
  Eigen::Matrix3d mount_;
  std::vector<Eigen::Vector3d> directions_;
  std::vector<RayIntersector> intersectors_;
  std::vector<LabelledRayIntersector> labelled_;
};

/** The sensor-frame unit ray directions of a configuration (what RangeSensor casts). */
std::vector<Eigen::Vector3d> rangeSensorRays(const RangeSensorConfig& config);

}  // namespace morphplan
