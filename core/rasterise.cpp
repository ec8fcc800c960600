// Primitives -> occupancy octree: a voxel is occupied when its centre lies inside a primitive.
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/errors.h"
#include "core/scene.h"

namespace morphplan {
namespace {

// Which horizontal axis a wall's openings are measured along: the slab's longer one.
int wallWidthAxis(const Primitive& p) {
  return p.size.x() <= p.size.y() ? 1 : 0;
}

bool insideGap(const Primitive::Gap& g, double u, double z, double cu) {
  const double du = std::abs(u - cu);
  const double dz = z - g.centre.z();
  if (g.shape == Primitive::Gap::Shape::Rectangle)
    return du <= 0.5 * g.width && std::abs(dz) <= 0.5 * g.height;
  // Cross: a width x armHeight bar (raised by armOffset) and an armWidth x height bar.
  const bool bar = du <= 0.5 * g.width && std::abs(dz - g.armOffset) <= 0.5 * g.armHeight;
  const bool post = du <= 0.5 * g.armWidth && std::abs(dz) <= 0.5 * g.height;
  return bar || post;
}

}  // namespace

bool primitiveContains(const Primitive& prim, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = p - prim.centre;
  switch (prim.kind) {
    case Primitive::Kind::Box: return (d.cwiseAbs().array() <= 0.5 * prim.size.array()).all();
    case Primitive::Kind::Cylinder:
      return d.x() * d.x() + d.y() * d.y() <= prim.radius * prim.radius &&
             std::abs(d.z()) <= 0.5 * prim.height;
    case Primitive::Kind::Wall: {
      if (!(d.cwiseAbs().array() <= 0.5 * prim.size.array()).all()) return false;
      const int axis = wallWidthAxis(prim);
      for (const auto& g : prim.gaps)
        if (insideGap(g, p[axis], p.z(), g.centre[axis])) return false;
      return true;
    }
  }
  return false;
}

Bounds primitiveBounds(const Primitive& prim) {
  Bounds b;
  Eigen::Vector3d half = 0.5 * prim.size;
  if (prim.kind == Primitive::Kind::Cylinder)
    half = Eigen::Vector3d(prim.radius, prim.radius, 0.5 * prim.height);
  b.min = prim.centre - half;
  b.max = prim.centre + half;
  return b;
}

std::shared_ptr<octomap::OcTree> rasterisePrimitives(const std::vector<Primitive>& primitives,
                                                     const Bounds& bounds, double resolution) {
  if (!std::isfinite(resolution) || resolution <= 0.0)
    throw InputError("resolution", "must be a positive number");
  auto tree = std::make_shared<octomap::OcTree>(resolution);
  constexpr int kOffset = 32768;  // OctoMap key of the cell whose lower corner is the origin
  // Collect every covered cell once (overlapping primitives would otherwise add log-odds
  // twice), in key order so the tree is built the same way every time.
  std::vector<std::uint64_t> cells;
  for (const auto& prim : primitives) {
    Bounds box = primitiveBounds(prim);
    box.min = box.min.cwiseMax(bounds.min);
    box.max = box.max.cwiseMin(bounds.max);
    if (box.min.hasNaN() || box.max.hasNaN()) continue;  // no cell of a NaN box (and no UB below)
    Eigen::Vector3i lo, hi;
    for (int a = 0; a < 3; ++a) {
      // Clamp before converting: a coordinate like 1e30 would overflow int (undefined behaviour).
      lo[a] = static_cast<int>(
          std::clamp(std::ceil(box.min[a] / resolution - 0.5), double(-kOffset), double(kOffset)));
      hi[a] = static_cast<int>(
          std::clamp(std::floor(box.max[a] / resolution - 0.5), double(-kOffset - 1), double(kOffset - 1)));
    }
    for (int i = lo.x(); i <= hi.x(); ++i)
      for (int j = lo.y(); j <= hi.y(); ++j)
        for (int k = lo.z(); k <= hi.z(); ++k) {
          const Eigen::Vector3d c((i + 0.5) * resolution, (j + 0.5) * resolution, (k + 0.5) * resolution);
          if (!primitiveContains(prim, c)) continue;
          cells.push_back((static_cast<std::uint64_t>(i + kOffset) << 32) |
                          (static_cast<std::uint64_t>(j + kOffset) << 16) |
                          static_cast<std::uint64_t>(k + kOffset));
        }
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  for (const std::uint64_t c : cells) {
    const octomap::OcTreeKey key(static_cast<octomap::key_type>((c >> 32) & 0xffff),
                                 static_cast<octomap::key_type>((c >> 16) & 0xffff),
                                 static_cast<octomap::key_type>(c & 0xffff));
    tree->updateNode(key, true, true);
  }
  tree->updateInnerOccupancy();
  return tree;
}

}  // namespace morphplan
