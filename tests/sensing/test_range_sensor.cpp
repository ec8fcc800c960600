// Ray endpoints of the range sensor against a wall at a known distance (the analytic oracle:
// a ray along d from o meets the plane x = 3 at o + (3 - o.x) / d.x d), field-of-view edges,
// determinism per seed, dropout and noise statistics, min range, the blind fault and the
// extra-geometry hook.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <set>

#include "sensing_test_util.h"
#include "sim/range_sensor.h"
#include "tests/factory/files.h"
#include "tests/factory/presets.h"

namespace morphplan {
namespace {

using test::cameraConfig;
using test::kWallFaceX;
using test::lidarConfig;
using test::wallTree;

constexpr double kDeg = M_PI / 180.0;
const Eigen::Vector3d kOrigin(0.0, 0.0, 1.0);

// Where a world-frame ray from `origin` meets the wall face, if within `maxRange`.
bool wallHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double maxRange,
             Eigen::Vector3d& at) {
  if (dir.x() <= 0.0) return false;
  const double t = (kWallFaceX - origin.x()) / dir.x();
  at = origin + t * dir;
  return t <= maxRange;
}

// Smallest distance from p to any point of `points`.
double nearest(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& points) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& q : points) best = std::min(best, (p - q).norm());
  return best;
}

TEST(RangeSensor, CameraRaysLieOnThePinholeGridWithExactFovEdges) {
  const RangeSensorConfig c = cameraConfig();
  const std::vector<Eigen::Vector3d> rays = rangeSensorRays(c);
  ASSERT_EQ(rays.size(), static_cast<std::size_t>(c.columns * c.rows));
  double azimuth[2] = {0.0, 0.0}, elevation[2] = {0.0, 0.0};  // min, max
  for (const auto& d : rays) {
    EXPECT_NEAR(d.norm(), 1.0, 1e-12);
    const double a = std::atan2(d.y(), d.x()), e = std::atan2(d.z(), d.x());
    azimuth[0] = std::min(azimuth[0], a), azimuth[1] = std::max(azimuth[1], a);
    elevation[0] = std::min(elevation[0], e), elevation[1] = std::max(elevation[1], e);
  }
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? -1.0 : 1.0;
    EXPECT_NEAR(azimuth[side], sign * 0.5 * c.horizontalFovDeg * kDeg, 1e-12);
    EXPECT_NEAR(elevation[side], sign * 0.5 * c.verticalFovDeg * kDeg, 1e-12);
  }
}

TEST(RangeSensor, NoiselessCameraHitsTheWallWhereThePlaneSaysAndNowhereElse) {
  const RangeSensorConfig c = cameraConfig();
  const RangeSensor sensor(c, wallTree(), 1);
  const RangeScan scan = sensor.scan(kOrigin, Eigen::Quaterniond::Identity(), 0.0);
  ASSERT_FALSE(scan.blind);
  EXPECT_EQ(scan.origin, kOrigin);
  EXPECT_EQ(scan.hits.size(), sensor.rayDirections().size());
  EXPECT_TRUE(scan.freeEnds.empty());
  // Every expected grid point (3, 3 u, 1 + 3 v) with u, v on the image-plane grid is hit; the
  // corners are the field of view's edges.
  const double tx = std::tan(0.5 * c.horizontalFovDeg * kDeg), ty = std::tan(0.5 * c.verticalFovDeg * kDeg);
  for (int row = 0; row < c.rows; ++row)
    for (int col = 0; col < c.columns; ++col) {
      const double u = -tx + 2.0 * tx * col / (c.columns - 1), v = -ty + 2.0 * ty * row / (c.rows - 1);
      const Eigen::Vector3d expected(kWallFaceX, kWallFaceX * u, 1.0 + kWallFaceX * v);
      EXPECT_LT(nearest(expected, scan.hits), 1e-5) << "row " << row << " column " << col;
    }
}

TEST(RangeSensor, RaysBeyondMaxRangeEndFreeAtMaxRange) {
  RangeSensorConfig c = cameraConfig();
  c.maxRangeM = 3.6;  // the wall is 3 m ahead: the outer rays reach it only beyond 3.6 m
  const RangeSensor sensor(c, wallTree(), 1);
  const RangeScan scan = sensor.scan(kOrigin, Eigen::Quaterniond::Identity(), 0.0);
  std::size_t expectedHits = 0;
  for (const auto& d : sensor.rayDirections()) {
    Eigen::Vector3d at;
    ASSERT_GT(std::abs(kWallFaceX / d.x() - c.maxRangeM), 0.01) << "a ray on the range boundary";
    if (wallHit(kOrigin, d, c.maxRangeM, at)) {
      ++expectedHits;
      EXPECT_LT(nearest(at, scan.hits), 1e-5);
    } else {
      EXPECT_LT(nearest(kOrigin + c.maxRangeM * d, scan.freeEnds), 1e-9);
    }
  }
  EXPECT_GT(expectedHits, 0u);
  EXPECT_EQ(scan.hits.size(), expectedHits);
  EXPECT_EQ(scan.freeEnds.size(), sensor.rayDirections().size() - expectedHits);
  for (const auto& h : scan.hits) EXPECT_LE((h - scan.origin).norm(), c.maxRangeM + 1e-9);
  for (const auto& f : scan.freeEnds) EXPECT_NEAR((f - scan.origin).norm(), c.maxRangeM, 1e-9);
}

TEST(RangeSensor, MountPitchAndBodyAttitudeTurnTheRays) {
  RangeSensorConfig c = cameraConfig();
  c.mountPitchDeg = 20.0;  // looks down
  c.mountOffset = Eigen::Vector3d(0.1, 0.0, 0.05);
  const RangeSensor sensor(c, wallTree(), 1);
  const RangeScan ahead = sensor.scan(kOrigin, Eigen::Quaterniond::Identity(), 0.0);
  const Eigen::Vector3d o = kOrigin + c.mountOffset;
  EXPECT_NEAR((ahead.origin - o).norm(), 0.0, 1e-12);
  // The centre ray (column 7, row 5 of 15 x 11) meets the wall 20 deg below the horizon.
  const Eigen::Vector3d centre(kWallFaceX, 0.0, o.z() - (kWallFaceX - o.x()) * std::tan(20.0 * kDeg));
  EXPECT_LT(nearest(centre, ahead.hits), 1e-5);
  double lowest = 1e9, highest = -1e9;
  for (const auto& h : ahead.hits) lowest = std::min(lowest, h.z()), highest = std::max(highest, h.z());
  // The top edge of the field of view is 29 - 20 = 9 deg above the horizon at its centre column.
  EXPECT_NEAR(highest, o.z() + (kWallFaceX - o.x()) * std::tan(9.0 * kDeg), 1e-4);
  // Turned round the body looks along -x, where nothing is: every ray ends free, behind it.
  const Eigen::Quaterniond back(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()));
  const RangeScan behind = sensor.scan(kOrigin, back, 0.0);
  EXPECT_TRUE(behind.hits.empty());
  EXPECT_EQ(behind.freeEnds.size(), sensor.rayDirections().size());
  EXPECT_NEAR((behind.origin - (kOrigin + Eigen::Vector3d(-0.1, 0.0, 0.05))).norm(), 0.0, 1e-12);
  for (const auto& f : behind.freeEnds) EXPECT_LT(f.x() - behind.origin.x(), 0.0);
}

TEST(RangeSensor, LidarBeamsSpanTheElevationAndColumnsTheRevolution) {
  const RangeSensorConfig c = lidarConfig();
  const std::vector<Eigen::Vector3d> rays = rangeSensorRays(c);
  ASSERT_EQ(rays.size(), static_cast<std::size_t>(c.columns * c.rows));
  std::set<long> elevations, azimuths;
  double lo = 1.0, hi = -1.0;
  for (const auto& d : rays) {
    const double e = std::asin(d.z());
    lo = std::min(lo, e), hi = std::max(hi, e);
    elevations.insert(std::lround(e / kDeg * 1000.0));
    azimuths.insert(std::lround(std::atan2(d.y(), d.x()) / kDeg * 1000.0));
  }
  EXPECT_NEAR(lo, -15.0 * kDeg, 1e-12);
  EXPECT_NEAR(hi, 15.0 * kDeg, 1e-12);
  EXPECT_EQ(elevations.size(), static_cast<std::size_t>(c.rows));
  EXPECT_EQ(azimuths.size(), static_cast<std::size_t>(c.columns));  // 0 and 360 not repeated
}

TEST(RangeSensor, LidarHitsTheWallOnlyAheadAndWithinRange) {
  const RangeSensorConfig c = lidarConfig();
  const RangeSensor sensor(c, wallTree(), 1);
  const RangeScan scan = sensor.scan(kOrigin, Eigen::Quaterniond::Identity(), 0.0);
  std::size_t expectedHits = 0;
  for (const auto& d : sensor.rayDirections()) {
    Eigen::Vector3d at;
    if (d.x() > 0.0) {
      ASSERT_GT(std::abs(kWallFaceX / d.x() - c.maxRangeM), 0.01);
    }
    if (wallHit(kOrigin, d, c.maxRangeM, at)) {
      ++expectedHits;
      EXPECT_LT(nearest(at, scan.hits), 1e-5);
    }
  }
  EXPECT_EQ(scan.hits.size(), expectedHits);
  EXPECT_EQ(scan.freeEnds.size(), sensor.rayDirections().size() - expectedHits);
  for (const auto& h : scan.hits) EXPECT_NEAR(h.x(), kWallFaceX, 1e-5);
}

TEST(RangeSensor, NoiseIsGaussianOnRangeAndHitsStayNearThePlane) {
  RangeSensorConfig c = cameraConfig();
  c.columns = 48, c.rows = 32;
  c.rangeNoiseStdM = 0.05;
  const RangeSensor sensor(c, wallTree(), 7);
  double sum = 0.0, sumSq = 0.0;
  std::size_t n = 0;
  for (int k = 0; k < 4; ++k) {
    const RangeScan scan = sensor.scan(kOrigin, Eigen::Quaterniond::Identity(), 0.1 * k);
    for (const auto& h : scan.hits) {
      const Eigen::Vector3d d = (h - scan.origin).normalized();
      const double measured = (h - scan.origin).norm(), truth = (kWallFaceX - scan.origin.x()) / d.x();
      EXPECT_LT(std::abs(h.x() - kWallFaceX), 6.0 * c.rangeNoiseStdM);
      sum += measured - truth, sumSq += (measured - truth) * (measured - truth), ++n;
    }
  }
  ASSERT_GT(n, 5000u);
  const double mean = sum / n, std = std::sqrt(sumSq / n - mean * mean);
  EXPECT_LT(std::abs(mean), 5.0 * c.rangeNoiseStdM / std::sqrt(static_cast<double>(n)));
  EXPECT_NEAR(std, c.rangeNoiseStdM, 0.05 * c.rangeNoiseStdM);
}

TEST(RangeSensor, DropoutFractionMatchesTheProbability) {
  RangeSensorConfig c = cameraConfig();
  c.columns = 48, c.rows = 32;
  c.dropoutProbability = 0.3;
  const RangeSensor sensor(c, wallTree(), 11);
  std::size_t rays = 0, returned = 0;
  for (int k = 0; k < 20; ++k) {
    const RangeScan scan = sensor.scan(kOrigin, Eigen::Quaterniond::Identity(), 0.05 * k);
    rays += sensor.rayDirections().size();
    returned += scan.hits.size() + scan.freeEnds.size();
  }
  const double n = static_cast<double>(rays), p = c.dropoutProbability;
  const double dropped = n - static_cast<double>(returned);
  EXPECT_NEAR(dropped, n * p, 5.0 * std::sqrt(n * p * (1.0 - p)));  // 5 sigma of the binomial
}

TEST(RangeSensor, SameSeedSameScanWhateverCameBefore) {
  RangeSensorConfig c = cameraConfig();
  c.rangeNoiseStdM = 0.02;
  c.dropoutProbability = 0.1;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()));
  const RangeSensor a(c, wallTree(), 42), b(c, wallTree(), 42), other(c, wallTree(), 43);
  const RangeScan first = a.scan(kOrigin, q, 1.5);
  b.scan(kOrigin, q, 0.5);  // an earlier scan must not shift the stream of the later one
  const RangeScan second = b.scan(kOrigin, q, 1.5);
  EXPECT_EQ(first.hits, second.hits);
  EXPECT_EQ(first.freeEnds, second.freeEnds);
  EXPECT_NE(first.hits, other.scan(kOrigin, q, 1.5).hits);
  EXPECT_NE(first.hits, a.scan(kOrigin, q, 1.6).hits);  // another time, another draw
}

TEST(RangeSensor, ReturnsNearerThanMinRangeAreDropped) {
  const RangeSensorConfig c = cameraConfig();  // min range 0.3 m
  const RangeSensor sensor(c, wallTree(0.2), 1);
  const RangeScan scan = sensor.scan(Eigen::Vector3d(0.0, 0.0, 1.0), Eigen::Quaterniond::Identity(), 0.0);
  EXPECT_TRUE(scan.hits.empty());
  EXPECT_TRUE(scan.freeEnds.empty());  // a blocked ray is not free either
  const RangeSensor farther(c, wallTree(0.5), 1);
  EXPECT_FALSE(
      farther.scan(Eigen::Vector3d(0.0, 0.0, 1.0), Eigen::Quaterniond::Identity(), 0.0).hits.empty());
}

TEST(RangeSensor, ASensorInsideAnObstacleSeesNothing) {
  RangeSensorConfig c = cameraConfig();
  c.minRangeM = 0.05;  // below the wall's thickness: a far-face return would be kept
  const RangeSensor sensor(c, wallTree(), 1);
  const RangeScan scan = sensor.scan(Eigen::Vector3d(3.13, 0.0, 1.0), Eigen::Quaterniond::Identity(), 0.0);
  EXPECT_TRUE(scan.hits.empty());
  EXPECT_TRUE(scan.freeEnds.empty());
}

TEST(RangeSensor, ANonFinitePoseSeesNothing) {
  const RangeSensor sensor(cameraConfig(), wallTree(), 1);
  const RangeScan scan =
      sensor.scan(Eigen::Vector3d(std::nan(""), 0.0, 1.0), Eigen::Quaterniond::Identity(), 0.0);
  EXPECT_TRUE(scan.hits.empty());
  EXPECT_TRUE(scan.freeEnds.empty());
}

// The wall's face exactly 0.04 m inside max range, its first voxel centre beyond: still seen.
TEST(RangeSensor, AFaceJustWithinMaxRangeIsSeen) {
  RangeSensorConfig c = cameraConfig();
  c.columns = 1, c.rows = 1;  // the boresight only
  c.maxRangeM = 3.04;
  const RangeSensor sensor(c, wallTree(), 1);
  const RangeScan scan = sensor.scan(kOrigin, Eigen::Quaterniond::Identity(), 0.0);
  ASSERT_EQ(scan.hits.size(), 1u);
  EXPECT_NEAR(scan.hits[0].x(), kWallFaceX, 1e-5);
}

TEST(RangeSensor, BlindFromTheFaultTimeOn) {
  RangeSensorConfig c = cameraConfig();
  c.blindFromS = 2.0;
  const RangeSensor sensor(c, wallTree(), 1);
  const RangeScan before = sensor.scan(kOrigin, Eigen::Quaterniond::Identity(), 1.99);
  EXPECT_FALSE(before.blind);
  EXPECT_FALSE(before.hits.empty());
  for (const double t : {2.0, 7.5}) {
    const RangeScan scan = sensor.scan(kOrigin, Eigen::Quaterniond::Identity(), t);
    EXPECT_TRUE(scan.blind);
    EXPECT_TRUE(scan.hits.empty());
    EXPECT_TRUE(scan.freeEnds.empty());
    EXPECT_EQ(scan.timeS, t);
  }
}

TEST(RangeSensor, ExtraIntersectorsJoinTheOctreeAndTheNearestWins) {
  const RangeSensorConfig c = cameraConfig();
  RangeSensor sensor(c, wallTree(), 1);
  std::size_t calls = 0;
  // A sphere of radius 0.5 at (1.5, 0, 1), seen by the central rays only.
  sensor.addIntersector([&calls](const Eigen::Vector3d& o, const Eigen::Vector3d& d, double maxRange,
                                 double) -> std::optional<double> {
    ++calls;
    const Eigen::Vector3d oc = o - Eigen::Vector3d(1.5, 0.0, 1.0);
    const double b = oc.dot(d), disc = b * b - (oc.squaredNorm() - 0.25);
    if (disc < 0.0) return std::nullopt;
    const double t = -b - std::sqrt(disc);
    if (t < 0.0 || t > maxRange) return std::nullopt;
    return t;
  });
  const RangeScan scan = sensor.scan(kOrigin, Eigen::Quaterniond::Identity(), 0.0);
  EXPECT_EQ(calls, sensor.rayDirections().size());
  std::size_t onSphere = 0;
  for (const auto& h : scan.hits) {
    const double r = (h - Eigen::Vector3d(1.5, 0.0, 1.0)).norm();
    if (std::abs(r - 0.5) < 1e-9)
      ++onSphere;
    else
      EXPECT_NEAR(h.x(), kWallFaceX, 1e-5);  // the rest still see the wall behind
  }
  EXPECT_GT(onSphere, 0u);
  EXPECT_LT(onSphere, scan.hits.size());
  EXPECT_EQ(scan.hits.size(), sensor.rayDirections().size());
}

// True when an occupied leaf of `tree` lies within `radius` of p (every leaf centre within the box
// p +- (radius + leaf half size) is tested).
bool occupiedNear(const octomap::OcTree& tree, const Eigen::Vector3d& p, double radius) {
  const double pad = radius + tree.getResolution();
  const octomap::point3d lo(p.x() - pad, p.y() - pad, p.z() - pad), hi(p.x() + pad, p.y() + pad, p.z() + pad);
  for (auto it = tree.begin_leafs_bbx(lo, hi), end = tree.end_leafs_bbx(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
    const double half = 0.5 * it.getSize();
    const Eigen::Vector3d nearestInLeaf = p.array().max(c.array() - half).min(c.array() + half).matrix();
    if ((nearestInLeaf - p).norm() <= radius) return true;
  }
  return false;
}

// The shipped sensors in the small narrow_gaps preset: every return lies on an occupied voxel
// (within the noise) and every free ray crosses no occupied voxel (sampled at a quarter voxel).
TEST(RangeSensor, ShippedSensorsSeeOnlyWhatIsThereInNarrowGaps) {
  const ScenePtr scene = test::presetScene("narrow_gaps");
  const octomap::OcTree& tree = *scene->octree;
  for (const std::string name : {"depth_camera", "lidar_16"}) {
    const RangeSensorConfig c = loadRangeSensorConfig(test::sourcePath("configs/sensors/" + name + ".yaml"));
    const RangeSensor sensor(c, scene->octree, 5);
    std::size_t hits = 0, frees = 0;
    for (double x = scene->start->position.x(); x < scene->goal->position.x(); x += 1.7) {
      const Eigen::Vector3d p(x, scene->start->position.y(), scene->start->position.z());
      const RangeScan scan = sensor.scan(p, Eigen::Quaterniond::Identity(), x);
      for (const auto& h : scan.hits) {
        const double range = (h - scan.origin).norm();
        EXPECT_GE(range, c.minRangeM);
        EXPECT_LE(range, c.maxRangeM);
        EXPECT_TRUE(occupiedNear(tree, h, 6.0 * c.rangeNoiseStdM + 1e-4)) << name << " hit " << h.transpose();
      }
      for (const auto& f : scan.freeEnds) {
        const Eigen::Vector3d d = f - scan.origin;
        for (double s = 0.0; s <= 1.0; s += 0.025 / d.norm()) {
          const Eigen::Vector3d q = scan.origin + s * d;
          const octomap::OcTreeNode* node = tree.search(q.x(), q.y(), q.z());
          ASSERT_FALSE(node && tree.isNodeOccupied(node)) << name << " free ray through " << q.transpose();
        }
      }
      hits += scan.hits.size(), frees += scan.freeEnds.size();
    }
    EXPECT_GT(hits, 0u) << name;
    EXPECT_GT(frees, 0u) << name;
  }
}

}  // namespace
}  // namespace morphplan
