#pragma once
// Scans synthesised in the tests themselves (no sensor code): random rays, and an analytic
// wall seen from a point; plus the full-rebuild oracle of the incremental field.
#include <octomap/OcTree.h>

#include <Eigen/Core>
#include <cmath>
#include <cstring>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "collision/distance_field.h"
#include "collision/known_map.h"

namespace morphplan::test {

/** One synthetic scan. */
struct Scan {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> hits, freeEnds;
  double maxRangeM = 2.0;
};

/** `rays` rays from a random origin in [lo, hi], uniform directions, ranges uniform in
 *  [0.2, 1.2 maxRange]: a return when within max range, else a free end at max range. */
inline Scan randomScan(std::mt19937_64& rng, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int rays,
                       double maxRangeM) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  Scan scan;
  scan.maxRangeM = maxRangeM;
  scan.origin = lo + (hi - lo).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
  for (int i = 0; i < rays; ++i) {
    Eigen::Vector3d d(g(rng), g(rng), g(rng));
    d.normalize();
    const double r = 0.2 + u(rng) * (1.2 * maxRangeM - 0.2);
    if (r <= maxRangeM)
      scan.hits.push_back(scan.origin + r * d);
    else
      scan.freeEnds.push_back(scan.origin + maxRangeM * d);
  }
  return scan;
}

/** An axis-aligned wall whose face towards -x is the plane x = faceX, spanning [yMin, yMax] x
 *  [zMin, zMax]. */
struct Wall {
  double faceX = 3.0, yMin = 1.0, yMax = 3.0, zMin = 0.5, zMax = 1.5;
};

/** A grid of columns x rows rays looking along +x over the field of view (degrees) from
 *  `origin`: a ray meeting the wall face within max range returns a hit 0.05 m behind the face
 *  (inside the wall's first voxel layer), any other ray a free end at max range. */
inline Scan wallScan(const Eigen::Vector3d& origin, const Wall& wall, double hFovDeg, double vFovDeg,
                     int columns, int rows, double maxRangeM) {
  Scan scan;
  scan.origin = origin;
  scan.maxRangeM = maxRangeM;
  const double deg = M_PI / 180.0;
  for (int c = 0; c < columns; ++c)
    for (int r = 0; r < rows; ++r) {
      const double yaw = (-0.5 + (c + 0.5) / columns) * hFovDeg * deg;
      const double pitch = (-0.5 + (r + 0.5) / rows) * vFovDeg * deg;
      const Eigen::Vector3d d(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                              std::sin(pitch));
      const double t = (wall.faceX + 0.05 - origin.x()) / d.x();
      const Eigen::Vector3d p = origin + t * d;
      if (t > 0.0 && t <= maxRangeM && p.y() >= wall.yMin && p.y() <= wall.yMax && p.z() >= wall.zMin &&
          p.z() <= wall.zMax)
        scan.hits.push_back(p);
      else
        scan.freeEnds.push_back(origin + maxRangeM * d);
    }
  return scan;
}

/** Inserts a scan into a map. */
inline MapUpdateStats insert(KnownMap& map, const Scan& scan) {
  return map.insertScan(scan.origin, scan.hits, scan.freeEnds, scan.maxRangeM);
}

/** Bits of a float (so -0 and 0, or two NaNs, are told apart). */
inline std::uint32_t bits(float v) {
  std::uint32_t b;
  std::memcpy(&b, &v, sizeof(b));
  return b;
}

/** Number of voxels whose stored value differs in bits, plus the number of cell midpoints
 *  (whose interpolation reads every tile apron) whose interpolated distance differs. */
inline std::size_t fieldDifferences(const DistanceField& a, const DistanceField& b) {
  if (a.dimensions() != b.dimensions()) return static_cast<std::size_t>(-1);
  std::size_t diff = 0;
  const Eigen::Vector3i n = a.dimensions();
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * a.resolution());
  for (int x = 0; x < n.x(); ++x)
    for (int y = 0; y < n.y(); ++y)
      for (int z = 0; z < n.z(); ++z) {
        diff += bits(static_cast<float>(a.voxelDistance(x, y, z))) !=
                bits(static_cast<float>(b.voxelDistance(x, y, z)));
        if (x + 1 < n.x() && y + 1 < n.y() && z + 1 < n.z()) {
          const Eigen::Vector3d p = a.voxelCentre(x, y, z) + half;
          diff += a.distance(p) != b.distance(p);
        }
      }
  return diff;
}

/** Serialised bytes of an octree (determinism checks). */
inline std::string treeBytes(const octomap::OcTree& tree) {
  std::ostringstream out;
  tree.writeBinaryConst(out);
  return out.str();
}

}  // namespace morphplan::test
