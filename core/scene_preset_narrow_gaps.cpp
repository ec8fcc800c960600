// narrow_gaps: the paper-like benchmark corridor. Walls across the corridor, each with a gap
// only a shrunken robot fits through (near the straight line) and an open end (alternating
// sides) as the max-size detour; dense pillars in between, kept 1 m clear of every wall so
// both the gaps and the open ends can be reached.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "core/scene_generator.h"

namespace morphplan::detail {
namespace {

constexpr double kFlightHeight = 1.5;
constexpr double kWallThickness = 0.2;
constexpr double kOpenEnd = 1.2;          // width of each wall's open end, m
constexpr double kGapHeight = 0.8;        // height of a gap window, m
constexpr double kWallKeepOut = 1.0;      // pillar-free distance before and after every wall, m
constexpr double kEndpointKeepOut = 1.5;  // pillar-free distance around start and goal, m
constexpr double kPillarSpacing = 0.7;    // min distance between pillar bounding circles, m
constexpr double kGapMargin = 0.05;       // min clearance per side for a min-size robot in a gap, m

struct Pillar {
  double x, y, radius;  // bounding circle
};

}  // namespace

namespace {

// Gap widths measured on the voxel grid: whole voxels in (2 r_min + 2 margin, 2 r_max).
std::vector<int> gapVoxelCounts(const SceneGeneratorOptions& o) {
  const double res = o.resolution;
  std::vector<int> gapVoxels;
  for (int n = 1; n * res < 2.0 * o.rMax; ++n)
    if (n * res > 2.0 * o.rMin + 2.0 * kGapMargin + 1e-9 && n * res < 2.0 * o.rMax - 1e-9)
      gapVoxels.push_back(n);
  if (gapVoxels.empty()) {
    std::ostringstream os;
    os << "no whole number of " << res << " m voxels lies between 2 r_min + " << 2 * kGapMargin
       << " and 2 r_max";
    throw InputError("resolution", os.str());
  }
  return gapVoxels;
}

// Wall i of the corridor, on the voxel grid: open at one end (alternating sides), with a gap
// near the straight start-goal line at about flight height and sometimes a second one.
Primitive gappedWall(int i, const SceneGeneratorOptions& o, const std::vector<int>& gapVoxels,
                     SceneRng& rng) {
  const double res = o.resolution, L = o.length, W = o.width, H = o.height;
  const long thickVox = std::max(1L, std::lround(kWallThickness / res));
  const long openVox = std::lround(kOpenEnd / res);
  const long widthVox = std::lround(W / res);
  const long gapHVox = std::lround(kGapHeight / res);
  const long heightVox = std::lround(H / res);
  const double nominal = L * (i + 1) / (o.wallCount + 1) + rng.uniform(-0.8, 0.8);
  const long x0 = std::lround(nominal / res) - thickVox / 2;
  const long x1 = x0 + thickVox;
  const bool openHigh = i % 2 == 0;  // open end alternates between y = W and y = 0
  const long y0 = openHigh ? 0 : openVox, y1 = openHigh ? widthVox - openVox : widthVox;
  Primitive wall;
  wall.kind = Primitive::Kind::Wall;
  wall.centre = Eigen::Vector3d(gridCoord(0.5 * (x0 + x1), res), gridCoord(0.5 * (y0 + y1), res), H / 2);
  wall.size = Eigen::Vector3d(gridCoord(x1 - x0, res), gridCoord(y1 - y0, res), H);

  auto addGap = [&](long yLo, long zLo, long n) {
    Primitive::Gap g;
    g.centre =
        Eigen::Vector3d(wall.centre.x(), gridCoord(yLo + 0.5 * n, res), gridCoord(zLo + 0.5 * gapHVox, res));
    g.width = gridCoord(n, res);
    g.height = gridCoord(gapHVox, res);
    wall.gaps.push_back(g);
  };
  // First gap: near the straight start-goal line, at about flight height.
  const long n1 = gapVoxels[rng.below(gapVoxels.size())];
  const long margin = std::lround(0.5 / res);
  long yLo = std::lround((W / 2 + rng.uniform(-1.0, 1.0)) / res - 0.5 * n1);
  yLo = std::clamp(yLo, y0 + margin, y1 - margin - n1);
  long zLo = std::lround((kFlightHeight + rng.uniform(-0.3, 0.3)) / res - 0.5 * gapHVox);
  zLo = std::clamp(zLo, 1L, heightVox - gapHVox - 1);
  addGap(yLo, zLo, n1);
  // Sometimes a second gap elsewhere in the wall, at another height.
  if (rng.unit() < 0.5) {
    const long n2 = gapVoxels[rng.below(gapVoxels.size())];
    const long lo = y0 + 2 * margin, hi = y1 - 2 * margin - n2;
    for (int attempt = 0; attempt < 20 && hi > lo; ++attempt) {
      const long y2 = lo + static_cast<long>(rng.below(static_cast<std::uint64_t>(hi - lo + 1)));
      if (std::abs(y2 - yLo) * res < 1.5) continue;
      const long zHi = heightVox - gapHVox - std::lround(0.5 / res);
      const long zMin = std::lround(0.5 / res);
      const long z2 =
          zMin + static_cast<long>(rng.below(static_cast<std::uint64_t>(std::max(1L, zHi - zMin + 1))));
      addGap(y2, z2, n2);
      break;
    }
  }
  return wall;
}

// Pillars: rejection sampling with a minimum spacing between bounding circles, so a
// max-size robot always fits between any two of them (0.7 m minus voxelisation > 2 r_max).
void addPillars(Scene& s, const SceneGeneratorOptions& o, const std::vector<double>& wallX, SceneRng& rng) {
  const double res = o.resolution, L = o.length, W = o.width, H = o.height;
  const int count = o.pillarCount >= 0 ? o.pillarCount : static_cast<int>(std::lround(2.0 * L));
  const double thick = gridCoord(std::max(1L, std::lround(kWallThickness / res)), res);
  std::vector<Pillar> placed;
  const long maxAttempts = 200L * count + 1000;
  for (long attempt = 0; attempt < maxAttempts && static_cast<int>(placed.size()) < count; ++attempt) {
    const bool box = rng.unit() < 0.35;
    const double size = roundMm(rng.uniform(0.15, 0.30));  // radius or half side
    const double bound = box ? size * std::sqrt(2.0) : size;
    const double x = roundMm(rng.uniform(0.0, L)), y = roundMm(rng.uniform(0.3, W - 0.3));
    bool ok = true;
    for (double wx : wallX) ok = ok && std::abs(x - wx) >= 0.5 * thick + kWallKeepOut + bound;
    for (const auto& e : {*s.start, *s.goal})
      ok = ok && std::hypot(x - e.position.x(), y - e.position.y()) >= kEndpointKeepOut + bound;
    for (const auto& p : placed) ok = ok && std::hypot(x - p.x, y - p.y) >= p.radius + bound + kPillarSpacing;
    if (!ok) continue;
    placed.push_back({x, y, bound});
    if (box)
      s.primitives.push_back(makeBox(Eigen::Vector3d(x, y, H / 2), Eigen::Vector3d(2 * size, 2 * size, H)));
    else
      s.primitives.push_back(makeCylinder(x, y, H / 2, size, H));
  }
}

}  // namespace

Scene generateNarrowGaps(std::uint64_t seed, const SceneGeneratorOptions& o) {
  requireRange(o.length, 10.0, 2000.0, "length");
  requireRange(o.width, 4.0, 100.0, "width");
  requireRange(o.height, 2.5, 50.0, "height");
  requireRange(o.resolution, 0.02, 0.2, "resolution");
  requireRange(o.wallCount, 1, 200, "wallCount");
  if (o.length / (o.wallCount + 1) < 4.0) throw InputError("wallCount", "walls must be at least 4 m apart");
  if (o.pillarCount < -1 || o.pillarCount > 100000)
    throw InputError("pillarCount", "must be -1 or in [0, 100000]");
  const std::vector<int> gapVoxels = gapVoxelCounts(o);

  SceneRng rng(seed);
  Scene s;
  s.name = "narrow_gaps";
  s.resolution = o.resolution;
  s.bounds.min = Eigen::Vector3d::Zero();
  s.bounds.max = Eigen::Vector3d(o.length, o.width, o.height);
  s.start = EndpointState{Eigen::Vector3d(1.0, o.width / 2, kFlightHeight), o.rMax};
  s.goal = EndpointState{Eigen::Vector3d(o.length - 1.0, o.width / 2, kFlightHeight), o.rMax};
  std::vector<double> wallX;
  for (int i = 0; i < o.wallCount; ++i) {
    s.primitives.push_back(gappedWall(i, o, gapVoxels, rng));
    wallX.push_back(s.primitives.back().centre.x());
  }
  addPillars(s, o, wallX, rng);
  finishScene(s);
  return s;
}

}  // namespace morphplan::detail
