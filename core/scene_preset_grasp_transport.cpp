// grasp_transport: a short room split by a wall whose only opening is a cross-shaped gap
// 8 cm wider (and higher) than the ring carrying the payload: a horizontal bar for the ring
// (2 r + 0.08 by h + 0.08) and a vertical post for the hanging box (its width + 0.08 by its
// height + 0.08). A few pillars stand before and after the wall, off the straight line.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "core/scene_generator.h"

namespace morphplan::detail {
namespace {

constexpr double kRes = 0.02;  // fine enough to hold the 8 cm margins exactly
constexpr double kLength = 8.0, kWidth = 4.0, kHeight = 3.0;
constexpr double kMargin = 0.08;      // total extra width/height of the gap, m
constexpr double kBodyHeight = 0.10;  // ring (collision cylinder) height h, m
constexpr double kWallThickness = 0.10;

// The gap's dimensions must be whole voxels so the octree holds them exactly.
long wholeVoxels(double length, const std::string& what) {
  const double n = length / kRes;
  if (std::abs(n - std::round(n)) > 1e-6) {
    std::ostringstream os;
    os << what << " (" << length << " m) is not a whole number of " << kRes << " m voxels";
    throw InputError("graspRadius", os.str());
  }
  return std::lround(n);
}

}  // namespace

Scene generateGraspTransport(std::uint64_t seed, const SceneGeneratorOptions& o) {
  requireRange(o.graspRadius, o.rMin, o.rMax, "graspRadius");
  const double r = o.graspRadius;
  Payload payload;  // the paper's 0.20 x 0.20 x 0.40 m, 0.160 kg box, centre 0.10 m below the ring
  const double payloadLow = payload.offset.z() - 0.5 * payload.size.z();
  const double payloadHigh = payload.offset.z() + 0.5 * payload.size.z();

  const double barWidth = 2 * r + kMargin, barHeight = kBodyHeight + kMargin;
  const double postWidth = payload.size.y() + kMargin, postHeight = payloadHigh - payloadLow + kMargin;
  const long barW = wholeVoxels(barWidth, "2 r + 0.08"), barH = wholeVoxels(barHeight, "h + 0.08");
  const long postW = wholeVoxels(postWidth, "payload width + 0.08");
  const long postH = wholeVoxels(postHeight, "payload height + 0.08");
  const double postOffset = 0.5 * (payloadLow + payloadHigh);  // post centre relative to the body
  // Centres a quarter voxel off the grid: an interval of n whole voxels then holds exactly n
  // voxel centres whatever the parity of n (no centre lies on an edge).
  const double yc = gridCoord(std::lround(kWidth / 2 / kRes) + 0.25, kRes);
  const double zBody = gridCoord(std::lround(1.5 / kRes) + 0.25, kRes);

  SceneRng rng(seed);
  Scene s;
  s.name = "grasp_transport";
  s.resolution = kRes;
  s.bounds.min = Eigen::Vector3d::Zero();
  s.bounds.max = Eigen::Vector3d(kLength, kWidth, kHeight);
  s.start = EndpointState{Eigen::Vector3d(1.0, yc, zBody), r};
  s.goal = EndpointState{Eigen::Vector3d(kLength - 1.0, yc, zBody), r};
  s.payload = payload;
  s.graspRadius = r;

  const long x0 = std::lround((kLength / 2 - kWallThickness / 2) / kRes);
  const long x1 = x0 + std::lround(kWallThickness / kRes);
  Primitive wall;
  wall.kind = Primitive::Kind::Wall;
  wall.centre = Eigen::Vector3d(gridCoord(0.5 * (x0 + x1), kRes), kWidth / 2, kHeight / 2);
  wall.size = Eigen::Vector3d(gridCoord(x1 - x0, kRes), kWidth, kHeight);
  Primitive::Gap cross;
  cross.shape = Primitive::Gap::Shape::Cross;
  // Micrometre rounding only tidies the decimals (1.405, not 1.4049999999999998); every edge
  // stays a quarter voxel from the nearest voxel centre.
  const auto tidy = [](double v) { return std::round(v * 1e6) / 1e6; };
  cross.centre = Eigen::Vector3d(wall.centre.x(), yc, tidy(zBody + postOffset));
  cross.width = gridCoord(barW, kRes);
  cross.armHeight = gridCoord(barH, kRes);
  cross.armWidth = gridCoord(postW, kRes);
  cross.height = gridCoord(postH, kRes);
  cross.armOffset = tidy(-postOffset);
  wall.gaps.push_back(cross);
  s.primitives.push_back(wall);

  // Two pillars on each side of the wall, beside the straight line (it stays clear), and a
  // crate on the floor.
  for (int side = 0; side < 2; ++side) {
    const double xlo = side == 0 ? 1.8 : kLength / 2 + 1.0, xhi = xlo + 1.2;
    for (int k = 0; k < 2; ++k) {
      const double radius = roundMm(rng.uniform(0.10, 0.20));
      const double sign = rng.unit() < 0.5 ? -1.0 : 1.0;
      double y = roundMm(yc + sign * (radius + rng.uniform(0.35, 1.0)));
      y = std::clamp(y, radius, kWidth - radius);
      s.primitives.push_back(makeCylinder(roundMm(rng.uniform(xlo, xhi)), y, kHeight / 2, radius, kHeight));
    }
  }
  const bool crateBefore = rng.unit() < 0.5;
  const Eigen::Vector3d crate(roundMm(rng.uniform(0.3, 0.5)), roundMm(rng.uniform(0.3, 0.5)),
                              roundMm(rng.uniform(0.4, 0.9)));
  const double cx = roundMm(crateBefore ? rng.uniform(2.0, 3.0) : rng.uniform(5.0, 6.0));
  const double sign = rng.unit() < 0.5 ? -1.0 : 1.0;
  const double cy = roundMm(yc + sign * (0.5 * crate.y() + rng.uniform(0.3, 1.0)));
  s.primitives.push_back(makeBox(Eigen::Vector3d(cx, cy, 0.5 * crate.z()), crate));
  finishScene(s);
  return s;
}

}  // namespace morphplan::detail
