// The OMPL validity checker and motion validator against ShapeClearance.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>

#include "collision/distance_field.h"
#include "collision/shape_clearance.h"
#include "core/scene.h"
#include "state_spaces/full_shape_motion_validator.h"
#include "state_spaces/full_shape_validity_checker.h"
#include "state_spaces/position_radius_state_space.h"

namespace morphplan {
namespace {

namespace ob = ompl::base;

struct World {
  Bounds bounds;
  ShapeClearancePtr clearance;
  std::shared_ptr<PositionRadiusStateSpace> space;
  ob::SpaceInformationPtr si;
  std::shared_ptr<FullShapeValidityChecker> checker;
  std::shared_ptr<FullShapeMotionValidator> motion;
};

World makeWorld(bool payload) {
  World w;
  w.bounds.min = Eigen::Vector3d(0, -1.5, 0);
  w.bounds.max = Eigen::Vector3d(4, 1.5, 2);
  Primitive wall;  // a slab at x = 2 with a 0.4 m square opening at (2, 0, 1)
  wall.kind = Primitive::Kind::Wall;
  wall.centre = Eigen::Vector3d(2.0, 0.0, 1.0);
  wall.size = Eigen::Vector3d(0.2, 3.0, 2.0);
  Primitive::Gap gap;
  gap.centre = wall.centre;
  gap.width = gap.height = 0.4;
  wall.gaps.push_back(gap);
  auto tree = rasterisePrimitives({wall}, w.bounds, 0.05);
  auto field = std::make_shared<const DistanceField>(*tree, w.bounds, 0.05, 2.0);
  BodyShape shape;
  shape.height = 0.10;
  if (payload) shape.payload = Payload{};
  w.clearance = std::make_shared<ShapeClearance>(field, shape, BodySampling{});
  w.space = std::make_shared<PositionRadiusStateSpace>(0.131, 0.211);
  w.space->setPositionBounds(w.bounds.min, w.bounds.max);
  w.si = std::make_shared<ob::SpaceInformation>(w.space);
  w.checker = std::make_shared<FullShapeValidityChecker>(w.si, w.clearance, w.bounds, 0.05);
  w.motion = std::make_shared<FullShapeMotionValidator>(w.si, w.checker);
  w.si->setStateValidityChecker(w.checker);
  w.si->setMotionValidator(w.motion);
  w.si->setup();
  return w;
}

TEST(FullShapeValidityChecker, AgreesWithShapeClearance) {
  for (bool payload : {false, true}) {
    World w = makeWorld(payload);
    ompl::RNG rng(7);
    ob::ScopedState<PositionRadiusStateSpace> s(w.space);
    int valid = 0, invalid = 0;
    for (int i = 0; i < 3000; ++i) {
      const Eigen::Vector3d p(rng.uniformReal(0.3, 3.7), rng.uniformReal(-1.2, 1.2),
                              rng.uniformReal(0.4, 1.6));
      const double r = rng.uniformReal(0.131, 0.211);
      s->setPosition(p);
      s->setRadius(r);
      const double c = w.clearance->clearance(p, r);
      EXPECT_EQ(w.checker->isValid(s.get()), c >= 0.05) << p.transpose() << " r " << r;
      EXPECT_NEAR(w.checker->clearance(s.get()), c - 0.05, 1e-12);
      (c >= 0.05 ? valid : invalid)++;
    }
    EXPECT_GT(valid, 100);
    EXPECT_GT(invalid, 100);
  }
}

TEST(FullShapeValidityChecker, RejectsABodyLeavingTheBounds) {
  World w = makeWorld(false);
  ob::ScopedState<PositionRadiusStateSpace> s(w.space);
  s->setPosition(Eigen::Vector3d(0.5, 1.5 - 0.15, 1.0));  // origin inside, ring outside at r = 0.2
  s->setRadius(0.2);
  EXPECT_FALSE(w.checker->isValid(s.get()));
  s->setPosition(Eigen::Vector3d(0.5, 1.5 - 0.25, 1.0));
  EXPECT_TRUE(w.checker->isValid(s.get()));
}

TEST(FullShapeMotionValidator, PassesTheGapOnlyWhenSmall) {
  World w = makeWorld(false);
  ob::ScopedState<PositionRadiusStateSpace> a(w.space), b(w.space);
  a->setPosition(Eigen::Vector3d(1.0, 0.0, 1.0));
  b->setPosition(Eigen::Vector3d(3.0, 0.0, 1.0));
  a->setRadius(0.131);
  b->setRadius(0.131);
  EXPECT_TRUE(w.motion->checkMotion(a.get(), b.get()));
  a->setRadius(0.211);
  b->setRadius(0.211);
  EXPECT_TRUE(w.checker->isValid(a.get()));
  EXPECT_TRUE(w.checker->isValid(b.get()));
  EXPECT_FALSE(w.motion->checkMotion(a.get(), b.get()));  // both ends free, the middle is not
}

TEST(FullShapeMotionValidator, LastValidStateIsValidAndBeforeTheWall) {
  World w = makeWorld(false);
  ob::ScopedState<PositionRadiusStateSpace> a(w.space), b(w.space), last(w.space);
  a->setPosition(Eigen::Vector3d(1.0, 0.8, 1.0));
  b->setPosition(Eigen::Vector3d(3.0, 0.8, 1.0));
  a->setRadius(0.15);
  b->setRadius(0.15);
  std::pair<ob::State*, double> lv(last.get(), 0.0);
  ASSERT_FALSE(w.motion->checkMotion(a.get(), b.get(), lv));
  EXPECT_TRUE(w.checker->isValid(last.get()));
  EXPECT_GT(lv.second, 0.2);
  EXPECT_LT(lv.second, 0.5);  // the wall's face is at x = 1.9, i.e. fraction 0.45
  EXPECT_LT(last->getPosition().x() + 0.15, 1.9);
}

TEST(FullShapeMotionValidator, ValidMotionsKeepHalfTheMarginEverywhere) {
  World w = makeWorld(true);
  ompl::RNG rng(11);
  ob::ScopedState<PositionRadiusStateSpace> a(w.space), b(w.space);
  int accepted = 0;
  for (int i = 0; i < 400; ++i) {
    w.space->allocDefaultStateSampler()->sampleUniform(a.get());
    w.space->allocDefaultStateSampler()->sampleUniform(b.get());
    if (!w.checker->isValid(a.get()) || !w.checker->isValid(b.get())) continue;
    if (!w.motion->checkMotion(a.get(), b.get())) continue;
    ++accepted;
    const Eigen::Vector3d pa = a->getPosition(), pb = b->getPosition();
    for (int k = 0; k <= 500; ++k) {
      const double s = k / 500.0;
      const double r = a->getRadius() + s * (b->getRadius() - a->getRadius());
      ASSERT_GE(w.clearance->clearance(pa + s * (pb - pa), r), 0.025 - 0.01)
          << "motion " << i << " at s = " << s;
    }
  }
  EXPECT_GT(accepted, 20);
}

}  // namespace
}  // namespace morphplan
