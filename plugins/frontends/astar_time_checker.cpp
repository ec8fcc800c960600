#include "plugins/frontends/astar_time_checker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace morphplan {

using Vec4 = Eigen::Vector4d;

AStarTimeChecker::AStarTimeChecker(const PlanningProblem& problem) : margin_(problem.safetyMargin) {
  if (problem.collision.moving && !problem.collision.moving->empty())
    moving_ = problem.collision.moving.get();
}

double AStarTimeChecker::stateClearance(const Vec4& s, double t) const {
  if (!moving_) return std::numeric_limits<double>::infinity();
  return moving_->clearance(s.head<3>(), s[3], t);
}

bool AStarTimeChecker::threatened(const Vec4& s, double t) const {
  if (!moving_) return false;
  return moving_->clearanceLowerBound(s.head<3>(), s[3], t, t + kThreatHorizonS) < margin_ + kThreatDistanceM;
}

bool AStarTimeChecker::motionFree(const StateAt& state, double T, double speed, double t0) const {
  if (!moving_) return true;
  // Depth first, earliest sub-interval first: the same motion always takes the same steps.
  std::vector<std::pair<double, double>> stack{{0.0, std::max(T, 0.0)}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    const Vec4 x = state(mid);
    const double bound = moving_->clearanceLowerBound(x.head<3>(), x[3], t0 + a, t0 + b) - speed * half;
    if (bound >= margin_) continue;
    if (half < 0.5 * kMinStepS || moving_->clearance(x.head<3>(), x[3], t0 + mid) < margin_) return false;
    stack.emplace_back(mid, b);
    stack.emplace_back(a, mid);
  }
  return true;
}

bool AStarTimeChecker::primitiveFree(const Vec4& p0, const Vec4& v0, const Vec4& u, double tau,
                                     double t0) const {
  // Velocity is linear along a primitive, so its norm peaks at an end.
  const Vec4 v1 = v0 + u * tau;
  const double speed =
      std::max(v0.head<3>().norm(), v1.head<3>().norm()) + std::max(std::abs(v0[3]), std::abs(v1[3]));
  return motionFree([&](double t) { return Vec4(p0 + v0 * t + 0.5 * u * t * t); }, tau, speed, t0);
}

bool AStarTimeChecker::cubicFree(const Vec4& p0, const Vec4& v0, const Vec4& c2, const Vec4& c3, double T,
                                 double t0) const {
  if (!moving_) return true;
  // The largest sampled rate plus the acceleration bound times half the sample spacing bounds
  // |v| + |v_r| over the whole shot (the acceleration 2 c2 + 6 c3 t is bounded at t = T).
  constexpr int kSamples = 16;
  const double acc = 2.0 * c2.head<3>().norm() + 6.0 * c3.head<3>().norm() * T + 2.0 * std::abs(c2[3]) +
                     6.0 * std::abs(c3[3]) * T;
  double speed = 0.0;
  for (int i = 0; i <= kSamples; ++i) {
    const double t = T * i / kSamples;
    const Vec4 v = v0 + 2.0 * c2 * t + 3.0 * c3 * t * t;
    speed = std::max(speed, v.head<3>().norm() + std::abs(v[3]));
  }
  speed += acc * 0.5 * T / kSamples;
  return motionFree([&](double t) { return Vec4(p0 + v0 * t + c2 * t * t + c3 * t * t * t); }, T, speed, t0);
}

bool AStarTimeChecker::segmentFree(const Vec4& a, const Vec4& v, double T, double t0) const {
  const double speed = v.head<3>().norm() + std::abs(v[3]);
  return motionFree([&](double t) { return Vec4(a + v * t); }, T, speed, t0);
}

}  // namespace morphplan
