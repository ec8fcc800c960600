// ShapeClearance: monotonicity in r, payload effect, gradients vs finite differences, early exit.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>
#include <random>

#include "collision/shape_clearance.h"
#include "collision_test_util.h"

namespace morphplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The oracle: the field's minimum over every sample point of the body, with no bound or skip.
double sampledMinimum(const ShapeClearance& c, const Eigen::Vector3d& p, double r) {
  const BodySamples& s = c.samples();
  double manual = kInf;
  for (std::size_t i = 0; i < s.ringDirections.size(); ++i)
    manual = std::min(manual, c.field().distance(p + s.cylinderPoint(i, r)));
  for (const Eigen::Vector3d& q : s.payloadPoints) manual = std::min(manual, c.field().distance(p + q));
  return manual;
}

class ShapeClearanceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = test::roomScene();
    field_ = DistanceField::fromScene(scene_);
  }
  ShapeClearance make(std::optional<Payload> payload = std::nullopt, BodySampling sampling = {}) const {
    BodyShape shape;
    shape.payload = payload;
    ShapeClearance c(field_, shape, sampling);
    c.setSkipMargin(kInf);
    return c;
  }
  Scene scene_;
  DistanceFieldPtr field_;
};

Eigen::Matrix3d tilt(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

TEST_F(ShapeClearanceTest, ShrinksAsRadiusGrows) {
  const ShapeClearance c = make();
  const Eigen::Vector3d p(1.7, 1.0, 1.0);  // wall face at x = 2.0
  double previous = kInf;
  for (double r = 0.131; r <= 0.2111; r += 0.01) {
    const double d = c.clearance(p, r);
    EXPECT_LT(d, previous);
    EXPECT_NEAR(d, 2.0 - 1.7 - r, 0.05) << "r = " << r;
    previous = d;
  }
  // And the gradient says so.
  EXPECT_LT(c.evaluate(p, 0.17, Eigen::Matrix3d::Identity()).dRadius, -0.9);
}

TEST_F(ShapeClearanceTest, MinimumOverSamplePointsAndUprightAgree) {
  const ShapeClearance c = make();
  const Eigen::Vector3d p(1.0, 2.5, 0.9);  // near the pillar
  const double r = 0.2;
  double manual = kInf;
  for (std::size_t i = 0; i < c.samples().ringDirections.size(); ++i)
    manual = std::min(manual, c.field().distance(p + c.samples().cylinderPoint(i, r)));
  EXPECT_DOUBLE_EQ(c.clearance(p, r), manual);
  const ClearanceResult res = c.evaluate(p, r, Eigen::Matrix3d::Identity());
  EXPECT_DOUBLE_EQ(res.clearance, manual);
  EXPECT_GE(res.activePoint, 0);
}

// clearance() skips body points the field's L1-Lipschitz bound proves cannot lower the minimum;
// the value must still be the plain minimum over every sample point, near walls, inside
// obstacles, at the grid's edge, with and without payload; and levelBound() must bound it.
TEST_F(ShapeClearanceTest, PointSkippingKeepsTheExactMinimum) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> ux(-0.3, 4.3), uz(-0.3, 2.3), ur(0.131, 0.211);
  for (const bool payload : {false, true}) {
    const ShapeClearance c = payload ? make(Payload{}) : make();
    int near = 0;
    for (int k = 0; k < 4000; ++k) {
      const Eigen::Vector3d p(ux(rng), ux(rng), uz(rng));
      const double r = ur(rng);
      const double manual = sampledMinimum(c, p, r);
      ASSERT_EQ(c.clearance(p, r), manual) << "payload " << payload << " at " << p.transpose() << " r " << r;
      // The upright early exit's second tier bounds every point from the ring-level centres.
      ASSERT_LE(c.levelBound(p, r), manual) << "payload " << payload << " at " << p.transpose() << " r " << r;
      near += manual < 0.3 ? 1 : 0;
    }
    EXPECT_GT(near, 400) << "the sample must reach the obstacles";
  }
}

TEST_F(ShapeClearanceTest, PayloadNearObstacleReducesClearance) {
  const ShapeClearance bare = make();
  const ShapeClearance loaded = make(Payload{});  // box hanging 0.3 m below the body origin
  const Eigen::Vector3d high(1.0, 1.0, 0.6);      // floor top at z = 0.2
  EXPECT_NEAR(bare.clearance(high, 0.2), 0.35, 0.05);
  EXPECT_NEAR(loaded.clearance(high, 0.2), 0.10, 0.05);
  // Payload bottom at 0.18, in the floor's top voxel (a two-voxel slab is flat inside, so
  // the gradient is only informative in its outer half voxel).
  const Eigen::Vector3d low(1.0, 1.0, 0.48);
  EXPECT_GT(bare.clearance(low, 0.2), 0.1);
  EXPECT_LT(loaded.clearance(low, 0.2), 0.0);
  const ClearanceResult res = loaded.evaluate(low, 0.2, Eigen::Matrix3d::Identity());
  EXPECT_GE(res.activePoint, static_cast<int>(loaded.samples().ringDirections.size()));
  EXPECT_EQ(res.dRadius, 0.0);  // payload points do not move with r
  EXPECT_GT(res.dPosition.z(), 0.9);
  EXPECT_GT(loaded.boundingRadius(0.2), bare.boundingRadius(0.2));
}

// Finite differences of evaluate() where the active point and its cell stay put.
void checkGradients(const ShapeClearance& c, std::uint32_t seed, int wanted) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(0.3, 3.7), uz(0.35, 1.7), ur(0.131, 0.211), ua(-0.4, 0.4);
  const double h = 1e-6;
  int tested = 0, attempts = 0;
  while (tested < wanted && attempts < 20000) {
    ++attempts;
    const Eigen::Vector3d p(ux(rng), ux(rng), uz(rng));
    const double r = ur(rng);
    const Eigen::Matrix3d R = tilt(ua(rng), ua(rng), 3 * ua(rng));
    const ClearanceResult res = c.evaluate(p, r, R);
    if (res.clearance > 0.3 || res.activePoint < 0) continue;  // only near obstacles
    auto same = [&](const Eigen::Vector3d& pp, double rr, const Eigen::Matrix3d& RR, double& value) {
      const ClearanceResult e = c.evaluate(pp, rr, RR);
      value = e.clearance;
      return e.activePoint == res.activePoint;
    };
    // The active point must sit away from cell boundaries so the interpolant is smooth.
    const std::size_t k = static_cast<std::size_t>(res.activePoint);
    const std::size_t nCyl = c.samples().ringDirections.size();
    const Eigen::Vector3d q =
        k < nCyl ? c.samples().cylinderPoint(k, r) : c.samples().payloadPoints[k - nCyl];
    const Eigen::Vector3d f = (p + R * q - c.field().origin()) / c.field().resolution();
    const Eigen::Vector3d frac = f - f.array().floor().matrix();
    if ((frac.array() < 0.01).any() || (frac.array() > 0.99).any()) continue;
    bool ok = true;
    Eigen::Vector3d fdP;
    for (int a = 0; a < 3 && ok; ++a) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[a] = h;
      double plus = 0, minus = 0;
      ok = same(p + e, r, R, plus) && same(p - e, r, R, minus);
      fdP[a] = (plus - minus) / (2 * h);
    }
    double plusR = 0, minusR = 0;
    ok = ok && same(p, r + h, R, plusR) && same(p, r - h, R, minusR);
    Eigen::Matrix3d fdRot;
    for (int i = 0; i < 3 && ok; ++i)
      for (int j = 0; j < 3 && ok; ++j) {
        Eigen::Matrix3d E = Eigen::Matrix3d::Zero();
        E(i, j) = h;
        double plus = 0, minus = 0;
        ok = same(p, r, R + E, plus) && same(p, r, R - E, minus);
        fdRot(i, j) = (plus - minus) / (2 * h);
      }
    if (!ok) continue;  // the minimum switched points: not differentiable there
    ++tested;
    EXPECT_TRUE(res.dPosition.isApprox(fdP, 1e-4) || (res.dPosition - fdP).norm() < 1e-4)
        << res.dPosition.transpose() << " vs " << fdP.transpose();
    EXPECT_NEAR(res.dRadius, (plusR - minusR) / (2 * h), 1e-4);
    EXPECT_LT((res.dRotation - fdRot).norm(), 1e-4) << res.dRotation << "\nvs\n" << fdRot;
  }
  EXPECT_EQ(tested, wanted);
}

TEST_F(ShapeClearanceTest, GradientsMatchFiniteDifferences) {
  checkGradients(make(), 1, 40);
}

TEST_F(ShapeClearanceTest, GradientsWithPayloadMatchFiniteDifferences) {
  checkGradients(make(Payload{}), 2, 30);
}

TEST_F(ShapeClearanceTest, PenaltySumMatchesPointsAndFiniteDifferences) {
  const ShapeClearance c = make(Payload{});
  const auto penalty = [](double v, double& value, double& slope) {
    value = v * v * v;
    slope = 3 * v * v;
  };
  const double margin = 0.1;
  const Eigen::Vector3d p(1.0, 2.5, 0.5);  // near the pillar and the floor
  const double r = 0.18;
  const Eigen::Matrix3d R = tilt(0.1, -0.15, 0.3);
  Eigen::Vector3d dP = Eigen::Vector3d::Zero();
  double dR = 0.0;
  Eigen::Matrix3d dRot = Eigen::Matrix3d::Zero();
  const double total = c.penaltySum(p, r, R, margin, penalty, dP, dR, dRot);
  // Sum over the points by hand.
  double manual = 0.0;
  const auto& s = c.samples();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Eigen::Vector3d q =
        i < s.ringDirections.size() ? s.cylinderPoint(i, r) : s.payloadPoints[i - s.ringDirections.size()];
    const double v = margin - c.field().distance(p + R * q);
    if (v > 0) manual += v * v * v;
  }
  ASSERT_GT(total, 0.0);
  EXPECT_NEAR(total, manual, 1e-12);
  // Central differences; the field's gradient jumps only on cell boundaries, and no point of
  // this fixed pose lies within h of one (else this check would be meaningless there).
  const double h = 1e-6;
  auto sum = [&](const Eigen::Vector3d& pp, double rr, const Eigen::Matrix3d& RR) {
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    double b = 0;
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    return c.penaltySum(pp, rr, RR, margin, penalty, a, b, m);
  };
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e[a] = h;
    EXPECT_NEAR(dP[a], (sum(p + e, r, R) - sum(p - e, r, R)) / (2 * h), 1e-4 * (1 + std::abs(dP[a])));
  }
  EXPECT_NEAR(dR, (sum(p, r + h, R) - sum(p, r - h, R)) / (2 * h), 1e-4 * (1 + std::abs(dR)));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Eigen::Matrix3d E = Eigen::Matrix3d::Zero();
      E(i, j) = h;
      EXPECT_NEAR(dRot(i, j), (sum(p, r, R + E) - sum(p, r, R - E)) / (2 * h),
                  1e-4 * (1 + std::abs(dRot(i, j))));
    }
  // Far from everything: nothing to penalise.
  Eigen::Vector3d zP = Eigen::Vector3d::Zero();
  double zR = 0;
  Eigen::Matrix3d zRot = Eigen::Matrix3d::Zero();
  EXPECT_EQ(c.penaltySum(Eigen::Vector3d(1.0, 1.0, 1.5), r, R, margin, penalty, zP, zR, zRot), 0.0);
  EXPECT_EQ(zP, Eigen::Vector3d::Zero());
}

TEST_F(ShapeClearanceTest, EarlyExitIsALowerBoundAndExactNearObstacles) {
  BodyShape shape;
  const ShapeClearance fast(field_, shape);  // default skip margin 0.5 m
  ASSERT_EQ(fast.skipMargin(), 0.5);
  const ShapeClearance exact = make();
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> ux(0.2, 3.8), uz(0.3, 1.8), ur(0.131, 0.211);
  int skipped = 0, evaluated = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p(ux(rng), ux(rng), uz(rng));
    const double r = ur(rng);
    const double e = exact.clearance(p, r);
    const double f = fast.clearance(p, r);
    const ClearanceResult fr = fast.evaluate(p, r, Eigen::Matrix3d::Identity());
    EXPECT_DOUBLE_EQ(fr.clearance, f);
    if (fr.activePoint < 0) {
      ++skipped;
      EXPECT_GT(f, 0.5);
      EXPECT_LE(f, e + 1e-12);
    } else {
      ++evaluated;
      EXPECT_DOUBLE_EQ(f, e);
    }
    if (e <= 0.5) {
      EXPECT_DOUBLE_EQ(f, e) << "within the skip margin the value is exact";
    }
  }
  EXPECT_GT(skipped, 20);
  EXPECT_GT(evaluated, 200);
}

// clearAbove() answers "clearance >= threshold" with the bounds and an early stop; its answer
// must be the plain minimum's over every sample point, for thresholds at and below the skip
// margin, near walls, inside obstacles and at the grid's edge, with and without payload.
TEST_F(ShapeClearanceTest, ClearAboveAgreesWithThePlainMinimum) {
  std::mt19937 rng(33);
  std::uniform_real_distribution<double> ux(-0.3, 4.3), uz(-0.3, 2.3), ur(0.131, 0.211);
  for (const bool payload : {false, true}) {
    BodyShape shape;
    if (payload) shape.payload = Payload{};
    ShapeClearance c(field_, shape);
    c.setSkipMargin(0.1);  // the A*'s sweeps: margin + 0.05
    int clear = 0, blocked = 0;
    for (int k = 0; k < 4000; ++k) {
      const Eigen::Vector3d p(ux(rng), ux(rng), uz(rng));
      const double r = ur(rng);
      const double manual = sampledMinimum(c, p, r);
      for (const double threshold : {0.1, 0.05, 0.0}) {
        ASSERT_EQ(c.clearAbove(p, r, threshold), manual >= threshold)
            << "payload " << payload << " at " << p.transpose() << " r " << r << " threshold " << threshold;
        ASSERT_EQ(c.clearAbove(p, r, threshold), c.clearance(p, r) >= threshold);
      }
      (manual >= 0.05 ? clear : blocked) += 1;
    }
    EXPECT_GT(clear, 400);
    EXPECT_GT(blocked, 400);
  }
}

}  // namespace
}  // namespace morphplan
