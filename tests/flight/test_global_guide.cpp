// The flight's global guide: the faces of the bounds block like walls, and steps through space
// that is not known free cost more, so the guide takes the seen way through a wall.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "pipeline/global_guide.h"

namespace morphplan::test {
namespace {

Bounds box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  Bounds b;
  b.min = lo;
  b.max = hi;
  return b;
}

// A wall at x in [2.0, 2.2] over the whole 4 x 2 x 2 m box but a slot z in [zLo, zHi] (all y).
void wallWithSlot(GlobalGuide& guide, double zLo, double zHi) {
  for (double x = 2.05; x < 2.2; x += 0.1)
    for (double y = 0.05; y < 2.0; y += 0.1)
      for (double z = 0.05; z < 2.0; z += 0.1)
        if (z < zLo || z > zHi) guide.markOccupied({x, y, z});
}

TEST(GlobalGuide, TheFacesOfTheBoundsBlockLikeWalls) {
  const Bounds b = box({0, 0, 0}, {4, 2, 2});
  const Eigen::Vector3d start(0.5, 1.0, 1.0), goal(3.5, 1.0, 1.0);
  // A slot right under the ceiling: its only cells clear of the wall's inflation (z 1.9-2.0)
  // lie within 0.15 m of the top face.
  GlobalGuide under(b, 0.1, 0.15);
  wallWithSlot(under, 1.7, 2.0);
  EXPECT_TRUE(under.blocked({1.0, 1.0, 1.95}));
  EXPECT_TRUE(under.blocked({0.05, 1.0, 1.0}));
  EXPECT_FALSE(under.blocked({1.0, 1.0, 1.75}));
  EXPECT_FALSE(under.path(start, goal).has_value());
  GlobalGuide middle(b, 0.1, 0.15);  // the same slot in the middle: the guide goes through it
  wallWithSlot(middle, 0.6, 1.4);
  const auto path = middle.path(start, goal);
  ASSERT_TRUE(path.has_value());
  for (std::size_t i = 1; i + 1 < path->size(); ++i) {
    const Eigen::Vector3d& p = (*path)[i];
    EXPECT_GE(std::min((p - b.min).minCoeff(), (b.max - p).minCoeff()), 0.15);
  }
}

// A wall at x = 3 across a 6 x 4 x 2 m box with two holes either side of the straight line
// (y 0.6-1.2 and 1.9-2.5, the line at y = 1.55 between them), so both ways are about as long.
// Only one side is known free; unknown steps cost 3x: the guide takes the hole on the seen side,
// whichever side that is.
TEST(GlobalGuide, StepsThroughUnknownSpaceCostMore) {
  const Bounds b = box({0, 0, 0}, {6, 4, 2});
  const Eigen::Vector3d start(0.5, 1.55, 1.0), goal(5.5, 1.55, 1.0);
  const auto throughWall = [&](const std::function<bool(const Eigen::Vector3d&)>& knownFree) {
    GlobalGuide guide(b, 0.1, 0.1);
    for (double y = 0.05; y < 4.0; y += 0.1)
      for (double z = 0.05; z < 2.0; z += 0.1)
        if (!(y > 0.6 && y < 1.2) && !(y > 1.9 && y < 2.5)) guide.markOccupied({3.05, y, z});
    guide.setKnowledge(knownFree, 3.0);
    const auto path = guide.path(start, goal);
    EXPECT_TRUE(path.has_value());
    double y = -1.0;
    for (const Eigen::Vector3d& p : path.value_or(std::vector<Eigen::Vector3d>{}))
      if (std::abs(p.x() - 3.05) < 0.06) y = p.y();
    return y;
  };
  EXPECT_GT(throughWall([](const Eigen::Vector3d& p) { return p.y() > 1.6; }), 1.9);
  EXPECT_LT(throughWall([](const Eigen::Vector3d& p) { return p.y() < 1.5; }), 1.2);
  GlobalGuide guide(b, 0.1, 0.1);
  EXPECT_THROW(guide.setKnowledge([](const Eigen::Vector3d&) { return true; }, 0.5), std::exception);
}

TEST(GlobalGuide, FirstNotKnownFreeWalksThePathUpToTheHorizon) {
  const std::vector<Eigen::Vector3d> path{{0, 0, 0}, {1, 0, 0}, {1, 2, 0}};
  const auto freeBelow = [](double y) { return [y](const Eigen::Vector3d& p) { return p.y() < y; }; };
  const auto at = firstNotKnownFree(path, 10.0, freeBelow(0.5));
  ASSERT_TRUE(at.has_value());
  EXPECT_NEAR(at->x(), 1.0, 1e-9);
  EXPECT_NEAR(at->y(), 0.5, 0.05 + 1e-9);
  EXPECT_GE(at->y(), 0.5);
  EXPECT_FALSE(firstNotKnownFree(path, 1.4, freeBelow(0.5)).has_value());   // beyond the horizon
  EXPECT_FALSE(firstNotKnownFree(path, 10.0, freeBelow(5.0)).has_value());  // all known free
}

}  // namespace
}  // namespace morphplan::test
