#include "plugins/frontends/astar_time_checker.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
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
  // clearanceLowerBound(...) < threshold, one obstacle at a time: any term below it decides,
  // and the cheap bound settles the far ones (obstacleLowerBound).
  const double threshold = margin_ + kThreatDistanceM;
  for (std::size_t k = 0; k < moving_->size(); ++k)
    if (moving_->obstacleLowerBound(k, s.head<3>(), s[3], t, t + kThreatHorizonS, threshold) < threshold)
      return true;
  return false;
}

bool AStarTimeChecker::motionFree(const StateAt& state, double T, double speed, double t0) const {
  if (!moving_) return true;
  // For each obstacle, a sub-interval's bound is no lower than its parent's (the mid state moves
  // at most `speed`, the obstacle at most its maxSpeed per second, and by less than the half-span
  // shrinks), so an obstacle whose bound keeps the margin on an interval is not bounded again on
  // its sub-intervals: the same decisions as bounding every obstacle everywhere, fewer distances.
  // One mask word: beyond 64 obstacles every one is bounded on every interval.
  const std::size_t n = moving_->size();
  const std::uint64_t all = n >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << n) - 1;
  struct Span {
    double a, b;
    std::uint64_t active;
  };
  // Depth first, earliest sub-interval first: the same motion always takes the same steps.
  std::vector<Span> stack{{0.0, std::max(T, 0.0), all}};
  while (!stack.empty()) {
    const Span span = stack.back();
    stack.pop_back();
    const double mid = 0.5 * (span.a + span.b), half = 0.5 * (span.b - span.a);
    const Vec4 x = state(mid);
    const double slack = speed * half, cutoff = margin_ + slack + 1e-9;
    std::uint64_t failing = 0;
    bool any = false;
    for (std::size_t k = 0; k < n; ++k) {
      if (k < 64 && !(span.active >> k & 1u)) continue;
      const double term = moving_->obstacleLowerBound(k, x.head<3>(), x[3], t0 + span.a, t0 + span.b, cutoff);
      if (term - slack >= margin_) continue;
      // The bound misses the margin: a collision when the interval is already at the shortest
      // step or the mid state itself violates it; halved otherwise.
      if (half < 0.5 * kMinStepS || moving_->obstacleClearance(k, x.head<3>(), x[3], t0 + mid) < margin_)
        return false;
      any = true;
      if (k < 64) failing |= std::uint64_t{1} << k;
    }
    if (!any) continue;
    const std::uint64_t keep = n > 64 ? all : failing;
    stack.push_back({mid, span.b, keep});
    stack.push_back({span.a, mid, keep});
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
