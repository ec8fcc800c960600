#include "plugins/frontends/kinodynamic_astar.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/errors.h"
#include "plugins/frontends/astar_node_pool.h"
#include "plugins/frontends/frontend_common.h"
#include "plugins/frontends/guide_distance_field.h"
#include "plugins/frontends/kinodynamic_heuristic.h"
#include "plugins/frontends/narrow_passage.h"
#include "state_spaces/clearance_sweep.h"
#include "state_spaces/full_shape_validity_checker.h"

namespace morphplan {

using Vec4 = Eigen::Vector4d;
using Clock = std::chrono::steady_clock;

namespace {

/** Clearance above safety margin + this is bounded, not computed exactly, in the sweeps, m. */
constexpr double kSweepSkipAboveMargin = 0.05;

struct Shot {
  double T = 0.0, cost = 0.0;
  Vec4 c2 = Vec4::Zero(), c3 = Vec4::Zero();
};

// A passage edge: the cubic shot from the parent to the passage entry, then the straight
// constant-velocity, constant-radius segment to the exit (the child's state).
struct MacroEdge {
  Shot shot;
  Vec4 entry = Vec4::Zero(), entryVel = Vec4::Zero();
  double segmentT = 0.0;
};

// Integral of ((r(t) - rMax)/rMax)^2 along a cubic r(t) over [0, T] (composite Simpson; the
// integrand is a degree-6 polynomial).
double cubicRadiusIntegral(double r0, double v0, double c2, double c3, double T, double rMax) {
  const int m = 32;
  double reg = 0.0;
  for (int i = 0; i <= m; ++i) {
    const double t = T * i / m;
    const double r = r0 + v0 * t + c2 * t * t + c3 * t * t * t;
    const double e = (r - rMax) / rMax;
    reg += (i == 0 || i == m ? 1.0 : (i % 2 ? 4.0 : 2.0)) * e * e;
  }
  return reg * T / (3.0 * m);
}

class Search {
 public:
  /** @param useGuide build the guide field (when the config enables it); @param maxExpansions
   *  stop with `capped()` after this many expansions (0: no cap); @param budget wall clock, s. */
  Search(const KinodynamicAStarConfig& cfg, const PlanningProblem& pb, bool useGuide,
         std::size_t maxExpansions, double budget)
      : buildGuide_(useGuide && cfg.guideHeuristic),
        maxExpansions_(maxExpansions),
        budget_(budget),
        cfg_(cfg),
        pb_(pb),
        clr_(*pb.collision.clearance),
        sweepClr_(*pb.collision.clearance),
        pool_(static_cast<std::size_t>(cfg.maxNodes)) {
    extent_ = BodyExtent::of(clr_);
    // Sweeps only need the clearance exactly near the margin: above it a lower bound just
    // shortens their steps, and the cheap bounds (one or three field queries instead of dozens)
    // hold much more often at a lower threshold. Validity is unchanged: a bound above the
    // threshold (>= margin) proves the pose clear.
    sweepClr_.setSkipMargin(std::min(sweepClr_.skipMargin(), pb.safetyMargin + kSweepSkipAboveMargin));
    rLo_ = pb.lowerRadius();
    rHi_ = pb.upperRadius();
    rMax_ = pb.robot->maxRadius();
    bounds_ = pb.scene->bounds;
    const bool fixedRadius = rHi_ - rLo_ < 1e-9;
    const DynamicLimits& L = pb.limits;
    const int na = cfg.accLevels, nr = fixedRadius ? 1 : cfg.radiusAccLevels;
    auto level = [](int i, int n, double max) { return n == 1 ? 0.0 : -max + 2.0 * max * i / (n - 1); };
    fixedRadius_ = fixedRadius;
    for (int ix = 0; ix < na; ++ix)
      for (int iy = 0; iy < na; ++iy)
        for (int iz = 0; iz < na; ++iz) {
          const Eigen::Vector3d a(level(ix, na, L.maxAcc), level(iy, na, L.maxAcc), level(iz, na, L.maxAcc));
          if (a.norm() > L.maxAcc * (1.0 + 1e-9)) continue;
          controls_.push_back(a);
        }
    for (int ir = 0; ir < nr; ++ir) radiusAccLevels_.push_back(level(ir, nr, L.maxRadiusAcc));
    for (int i = 0; i < cfg.tauLevels; ++i) {
      const double f = cfg.tauLevels == 1 ? 1.0 : static_cast<double>(i + 1) / cfg.tauLevels;
      taus_.push_back(cfg.tauLevels == 1
                          ? cfg.maxTau
                          : cfg.minTau + (cfg.maxTau - cfg.minTau) * (i) / (cfg.tauLevels - 1));
      initTaus_.push_back(cfg.initMaxTau * f);
    }
  }

  FrontEndResult run() {
    const auto t0 = Clock::now();
    FrontEndResult res;
    auto finish = [&](PlanStatus s, const std::string& msg) {
      res.status = s;
      res.message = msg;
      res.stats.expandedNodes = expanded_;
      res.stats.wallTimeS = std::chrono::duration<double>(Clock::now() - t0).count();
      return res;
    };
    const double budget = budget_;
    const Vec4 start(pb_.startPosition.x(), pb_.startPosition.y(), pb_.startPosition.z(),
                     std::clamp(pb_.startRadius, rLo_, rHi_));
    const double startClr = stateClearance(start);
    if (!(startClr >= pb_.safetyMargin))
      return finish(PlanStatus::StartInCollision, "the start state violates the safety margin or the bounds");
    goal_ = Vec4(pb_.goalPosition.x(), pb_.goalPosition.y(), pb_.goalPosition.z(),
                 std::clamp(pb_.goalRadius, rLo_, rHi_));
    if (!(stateClearance(goal_) >= pb_.safetyMargin)) {
      // Adaptive mode: the goal may still be reachable at a smaller radius.
      bool found = false;
      for (double r = goal_[3] - 0.005; r >= rLo_ - 1e-12 && pb_.radiusMode == RadiusMode::Adaptive;
           r -= 0.005) {
        Vec4 g = goal_;
        g[3] = std::max(r, rLo_);
        if (stateClearance(g) >= pb_.safetyMargin) {
          goal_ = g;
          found = true;
          break;
        }
      }
      if (!found)
        return finish(PlanStatus::GoalInCollision, "the goal violates the safety margin or the bounds");
    }

    if (buildGuide_ && pb_.collision.field) {
      GuideCostModel costs;
      if (cfg_.guideRadiusPenalty && !fixedRadius_) {
        costs.penaltyWeight = cfg_.radiusWeight / cfg_.wTime;
        costs.rLo = rLo_;
        costs.rHi = rHi_;
        costs.rMax = rMax_;
        costs.margin = pb_.safetyMargin;
      }
      guide_.build(*pb_.collision.field, bounds_, goal_.head<3>(), cfg_.guideResolution,
                   rLo_ + pb_.safetyMargin, cfg_.guideTolerance, costs);
      // A start the coarse grid cannot connect to the goal leaves the plain OBVP heuristic.
      useGuide_ = guide_.distance(start.head<3>()) >= 0.0;
      if (useGuide_ && cfg_.passages && cfg_.passageAttempts > 0) findPassages(start);
    }
    bestDistance_ = (start - goal_).head<3>().norm();

    AStarNode sn;
    sn.p = start;
    sn.v << pb_.startVelocity, 0.0;
    sn.key = keyOf(sn.p);
    sn.g = 0.0;
    sn.f = cfg_.lambdaHeu * heuristic(sn.p, sn.v);
    clearance_.push_back(startClr);
    pool_.pushOpen(pool_.add(sn));

    while (true) {
      if ((expanded_ & 15) == 0 && std::chrono::duration<double>(Clock::now() - t0).count() > budget)
        return finish(PlanStatus::Timeout, "time budget exhausted");
      const int cur = pool_.popOpen();
      if (cur < 0) return finish(PlanStatus::NoPath, "search space exhausted");
      pool_[cur].closed = true;
      if (!pool_[cur].checked) {
        const AStarNode& n = pool_[cur];
        const AStarNode& parent = pool_[n.parent];
        double endClr = 0.0;
        if (!primitiveFree(parent, clearance_[static_cast<std::size_t>(n.parent)], n.input, n.duration, n.v,
                           endClr)) {
          pool_.forget(n.key, cur);
          continue;
        }
        pool_[cur].checked = true;
        clearance_[static_cast<std::size_t>(cur)] = endClr;
      }
      ++expanded_;
      const AStarNode node = pool_[cur];
      const double toGoal = (node.p.head<3>() - goal_.head<3>()).norm();
      if (toGoal <= cfg_.shotDistance) {
        Shot shot;
        if (tryShot(node, clearance_[static_cast<std::size_t>(cur)], shot)) {
          buildResult(cur, shot, res);
          return finish(PlanStatus::Success, "");
        }
      }
      if (maxExpansions_ > 0) {
        // Stall detection (deterministic: counts expansions, not time).
        if (toGoal < bestDistance_ - 0.5) {
          bestDistance_ = toGoal;
          sinceProgress_ = 0;
        } else if (++sinceProgress_ >= maxExpansions_) {
          capped_ = true;
          return finish(PlanStatus::Timeout, "stalled: no progress towards the goal");
        }
      }
      if (!passages_.empty()) {
        if (tryPassages(cur) == PlanStatus::OutOfNodes)
          return finish(PlanStatus::OutOfNodes,
                        "node pool of " + std::to_string(cfg_.maxNodes) + " exhausted");
      }
      const std::vector<double>& taus = node.parent < 0 ? initTaus_ : taus_;
      for (const double tau : taus) {
        radiusControls(node, tau, radiusCtl_);
        for (const double ur : radiusCtl_)
          for (const Eigen::Vector3d& a : controls_) {
            const Vec4 u(a.x(), a.y(), a.z(), ur);
            const Vec4 p1 = node.p + node.v * tau + 0.5 * u * tau * tau;
            const Vec4 v1 = node.v + u * tau;
            if (v1.head<3>().norm() > pb_.limits.maxVel || std::abs(v1[3]) > pb_.limits.maxRadiusRate)
              continue;
            if (!radiusInRange(node.p[3], node.v[3], u[3], tau)) continue;
            const std::uint64_t key = keyOf(p1);
            if (key == node.key) continue;
            const int existing = pool_.find(key);
            if (existing >= 0 && pool_[existing].closed) continue;
            const double g =
                node.g + primitiveCost(u, node.p[3], node.v[3], tau, rMax_, cfg_.radiusWeight, cfg_.wTime);
            if (existing >= 0 && g >= pool_[existing].g) continue;
            double endClr = -1.0;
            if (cfg_.lazyCollision) {
              // Lazy: only the end state now (one clearance evaluation); the sweep on expansion.
              if (!(stateClearance(p1) >= pb_.safetyMargin)) continue;
            } else if (!primitiveFree(node, clearance_[static_cast<std::size_t>(cur)], u, tau, v1, endClr)) {
              continue;
            }
            const double f = g + cfg_.lambdaHeu * heuristic(p1, v1);
            if (existing >= 0) {
              AStarNode& e = pool_[existing];
              e.p = p1;
              e.v = v1;
              e.input = u;
              e.duration = tau;
              e.g = g;
              e.f = f;
              e.parent = cur;
              e.checked = !cfg_.lazyCollision;
              e.macro = -1;
              clearance_[static_cast<std::size_t>(existing)] = endClr;
              pool_.pushOpen(existing);
            } else {
              AStarNode n;
              n.p = p1;
              n.v = v1;
              n.input = u;
              n.duration = tau;
              n.g = g;
              n.f = f;
              n.parent = cur;
              n.key = key;
              n.checked = !cfg_.lazyCollision;
              const int idx = pool_.add(n);
              if (idx < 0)
                return finish(PlanStatus::OutOfNodes,
                              "node pool of " + std::to_string(cfg_.maxNodes) + " exhausted");
              clearance_.push_back(endClr);
              pool_.pushOpen(idx);
            }
          }
      }
    }
  }

  /** True when run() stopped at the expansion cap. */
  bool capped() const { return capped_; }
  /** Number of usable narrow passages found. */
  std::size_t passageCount() const { return passages_.size(); }

 private:
  bool buildGuide_ = false;
  std::size_t maxExpansions_ = 0;
  double budget_ = 1.0;
  bool capped_ = false;
  // OBVP to the goal over durations the speed bounds allow (admissible, and far more informed
  // than the unconstrained optimum over long distances, whose cost only grows like sqrt(d)).
  ObvpSolution obvp(const Vec4& p, const Vec4& v) const {
    return solveObvp(p, v, goal_, cfg_.wTime,
                     minimumDuration(p, goal_, pb_.limits.maxVel, pb_.limits.maxRadiusRate));
  }
  // Heuristic: the same OBVP, but its duration bound also counts the obstacle-aware distance
  // to go d (no motion covers d faster than d / v_max).
  double heuristic(const Vec4& p, const Vec4& v) const {
    double minT = minimumDuration(p, goal_, pb_.limits.maxVel, pb_.limits.maxRadiusRate);
    if (useGuide_) {
      const double d = guide_.distance(p.head<3>());
      if (d > 0.0) minT = std::max(minT, d / pb_.limits.maxVel);
    }
    return solveObvp(p, v, goal_, cfg_.wTime, minT).cost;
  }

  std::uint64_t keyOf(const Vec4& p) const {
    auto cell = [](double x, double lo, double res) {
      return static_cast<std::uint64_t>(std::clamp(std::floor((x - lo) / res), 0.0, 65535.0));
    };
    return cell(p.x(), bounds_.min.x(), cfg_.resolution) |
           cell(p.y(), bounds_.min.y(), cfg_.resolution) << 16 |
           cell(p.z(), bounds_.min.z(), cfg_.resolution) << 32 |
           cell(p[3], rLo_, cfg_.radiusResolution) << 48;
  }

  double stateClearance(const Vec4& s) const {
    if (!extent_.inside(bounds_, s.head<3>(), s[3])) return -1e9;
    return sweepClr_.clearance(s.head<3>(), s[3]);
  }

  // Radius accelerations to try from node n over tau: the fixed levels, the ones landing on
  // each target radius, and the one stopping the radius rate (deduplicated, within alpha_max).
  void radiusControls(const AStarNode& n, double tau, std::vector<double>& out) const {
    out.clear();
    if (fixedRadius_) {
      out.push_back(0.0);
      return;
    }
    const double alpha = pb_.limits.maxRadiusAcc * (1.0 + 1e-9);
    auto add = [&](double u) {
      if (std::abs(u) > alpha) return;
      for (double e : out)
        if (std::abs(e - u) < 1e-6) return;
      out.push_back(u);
    };
    for (double u : radiusAccLevels_) add(u);
    const int nt = cfg_.radiusLevels;
    for (int i = 0; i < nt; ++i) {
      const double target = nt == 1 ? rHi_ : rLo_ + (rHi_ - rLo_) * i / (nt - 1);
      add(2.0 * (target - n.p[3] - n.v[3] * tau) / (tau * tau));
    }
    add(-n.v[3] / tau);
  }

  bool radiusInRange(double r0, double vr0, double ar, double tau) const {
    auto r = [&](double t) { return r0 + vr0 * t + 0.5 * ar * t * t; };
    double lo = std::min(r0, r(tau)), hi = std::max(r0, r(tau));
    if (std::abs(ar) > 1e-12) {
      const double ts = -vr0 / ar;
      if (ts > 0.0 && ts < tau) {
        lo = std::min(lo, r(ts));
        hi = std::max(hi, r(ts));
      }
    }
    return lo >= rLo_ - 1e-9 && hi <= rHi_ + 1e-9;
  }

  bool primitiveFree(const AStarNode& n, double startClr, const Vec4& u, double tau, const Vec4& v1,
                     double& endClr) {
    // Velocity is linear along a primitive, so its norm peaks at an end.
    const double speed =
        std::max(n.v.head<3>().norm(), v1.head<3>().norm()) + std::max(std::abs(n.v[3]), std::abs(v1[3]));
    const SweepResult sw = sweepClearance(
        sweepClr_, pb_.safetyMargin, speed * tau, cfg_.checkNum, startClr,
        [&](double s, Eigen::Vector3d& p, double& r) {
          const double t = s * tau;
          const Vec4 x = n.p + n.v * t + 0.5 * u * t * t;
          p = x.head<3>();
          r = x[3];
        },
        [&](const Eigen::Vector3d& p, double r) { return extent_.slack(bounds_, p, r); });
    endClr = sw.endClearance;
    return sw.valid;
  }

  /** Sweeps the cubic x(t) = p + v t + c2 t^2 + c3 t^3, t in [0, T], from node n (shots to the
   *  goal and to passage entries). Its caller has checked the limits, so body points move at most
   *  (v_max + omega_max) per second. */
  bool cubicIsFree(const AStarNode& n, const Vec4& c2, const Vec4& c3, double T, double startClr) const {
    const double speed = pb_.limits.maxVel + pb_.limits.maxRadiusRate;
    const SweepResult sw = sweepClearance(
        sweepClr_, pb_.safetyMargin, speed * T, cfg_.checkNum, startClr,
        [&](double s, Eigen::Vector3d& p, double& r) {
          const double t = s * T;
          const Vec4 x = n.p + n.v * t + c2 * t * t + c3 * t * t * t;
          p = x.head<3>();
          r = x[3];
        },
        [&](const Eigen::Vector3d& p, double r) { return extent_.slack(bounds_, p, r); });
    return sw.valid;
  }

  bool tryShot(const AStarNode& n, double startClr, Shot& out) {
    const ObvpSolution sol = obvp(n.p, n.v);
    if (sol.duration <= 0.0) return false;
    static const double kScales[] = {1.0, 1.3, 1.7, 2.2, 3.0};
    for (const double scale : kScales) {
      const double T = sol.duration * scale;
      if (!shotWithinLimits(n.p, n.v, goal_, T, pb_.limits, rLo_, rHi_)) continue;
      Vec4 c2, c3;
      obvpCoefficients(n.p, n.v, goal_, Vec4::Zero(), T, c2, c3);
      if (!cubicIsFree(n, c2, c3, T, startClr)) continue;
      out.T = T;
      out.c2 = c2;
      out.c3 = c3;
      double effort = 0.0;
      for (int k = 0; k < 4; ++k) effort += obvpAxisEffort(n.p[k], n.v[k], goal_[k], 0.0, T);
      const double reg = cubicRadiusIntegral(n.p[3], n.v[3], c2[3], c3[3], T, rMax_);
      out.cost = effort + cfg_.radiusWeight * reg + cfg_.wTime * T;
      return true;
    }
    return false;
  }

  void findPassages(const Vec4& start) {
    NarrowPassageOptions o;
    o.rLo = rLo_;
    o.rHi = rHi_;
    o.margin = pb_.safetyMargin;
    const StateClearanceFn sc = [this](const Eigen::Vector3d& p, double r) {
      if (!extent_.inside(bounds_, p, r)) return -1e9;
      return clr_.clearance(p, r);
    };
    passages_ = findNarrowPassages(guide_, clr_, sc, start.head<3>(), goal_.head<3>(), o);
    const double speed = cfg_.passageSpeedFraction * pb_.limits.maxVel;
    std::vector<NarrowPassage> kept;
    for (const NarrowPassage& p : passages_) {
      // The straight segment does not depend on the node: check it once with the same sweep.
      const double len = (p.exit - p.entry).norm();
      const SweepResult sw = sweepClearance(
          sweepClr_, pb_.safetyMargin, len, cfg_.checkNum, -1.0,
          [&](double s, Eigen::Vector3d& q, double& r) {
            q = p.entry + s * (p.exit - p.entry);
            r = p.radius;
          },
          [&](const Eigen::Vector3d& q, double r) { return extent_.slack(bounds_, q, r); });
      if (sw.valid && speed > 0.0 && len > 1e-6) kept.push_back(p);
    }
    passages_ = kept;
    attempts_.assign(passages_.size(), 0);
  }

  // Shots from a popped node to the entries of the passages just ahead of it; each success adds
  // the passage exit as a child.
  PlanStatus tryPassages(int cur) {
    const AStarNode node = pool_[cur];
    const double speed = cfg_.passageSpeedFraction * pb_.limits.maxVel;
    for (std::size_t i = 0; i < passages_.size(); ++i) {
      const NarrowPassage& P = passages_[i];
      if (attempts_[i] >= cfg_.passageAttempts) continue;
      const Eigen::Vector3d toEntry = P.entry - node.p.head<3>();
      if (toEntry.norm() > cfg_.passageShotDistance || P.axis.dot(toEntry) <= 0.05) continue;
      Vec4 exitState;
      exitState << P.exit, P.radius;
      const std::uint64_t key = keyOf(exitState);
      const int existing = pool_.find(key);
      if (existing >= 0 && pool_[existing].closed) continue;
      ++attempts_[i];
      MacroEdge mc;
      mc.entry << P.entry, P.radius;
      mc.entryVel << speed * P.axis, 0.0;
      if (!passageShot(node, clearance_[static_cast<std::size_t>(cur)], mc)) continue;
      const double segLen = (P.exit - P.entry).norm();
      mc.segmentT = segLen / speed;
      const double e = (P.radius - rMax_) / rMax_;
      const double g = node.g + mc.shot.cost + (cfg_.radiusWeight * e * e + cfg_.wTime) * mc.segmentT;
      if (existing >= 0 && g >= pool_[existing].g) continue;
      const Vec4 v1 = mc.entryVel;
      const double f = g + cfg_.lambdaHeu * heuristic(exitState, v1);
      macros_.push_back(mc);
      AStarNode n;
      n.p = exitState;
      n.v = v1;
      n.input.setZero();
      n.duration = mc.shot.T + mc.segmentT;
      n.g = g;
      n.f = f;
      n.parent = cur;
      n.key = key;
      n.checked = true;
      n.macro = static_cast<int>(macros_.size() - 1);
      const double endClr = stateClearance(exitState);
      if (existing >= 0) {
        n.closed = false;
        pool_[existing] = n;
        clearance_[static_cast<std::size_t>(existing)] = endClr;
        pool_.pushOpen(existing);
      } else {
        const int idx = pool_.add(n);
        if (idx < 0) return PlanStatus::OutOfNodes;
        clearance_.push_back(endClr);
        pool_.pushOpen(idx);
      }
    }
    return PlanStatus::Success;
  }

  // The cheapest feasible cubic from node n to the passage entry (mc.entry, mc.entryVel) over a
  // few durations, checked against every limit and for collision.
  bool passageShot(const AStarNode& n, double startClr, MacroEdge& mc) {
    const Vec4& pe = mc.entry;
    const Vec4& ve = mc.entryVel;
    const double tMin =
        std::max({minimumDuration(n.p, pe, pb_.limits.maxVel, pb_.limits.maxRadiusRate), 1e-3});
    static const double kScales[] = {1.0, 1.25, 1.5, 1.8, 2.2, 2.7, 3.3};
    std::pair<double, double> cand[7];
    for (int i = 0; i < 7; ++i) {
      const double T = tMin * kScales[i];
      double effort = 0.0;
      for (int k = 0; k < 4; ++k) effort += obvpAxisEffort(n.p[k], n.v[k], pe[k], ve[k], T);
      cand[i] = {effort + cfg_.wTime * T, T};
    }
    std::sort(cand, cand + 7);
    for (const auto& c : cand) {
      const double T = c.second;
      if (!shotWithinLimits(n.p, n.v, pe, ve, T, pb_.limits, rLo_, rHi_)) continue;
      Vec4 c2, c3;
      obvpCoefficients(n.p, n.v, pe, ve, T, c2, c3);
      if (!cubicIsFree(n, c2, c3, T, startClr)) continue;
      mc.shot.T = T;
      mc.shot.c2 = c2;
      mc.shot.c3 = c3;
      mc.shot.cost =
          c.first + cfg_.radiusWeight * cubicRadiusIntegral(n.p[3], n.v[3], c2[3], c3[3], T, rMax_);
      return true;
    }
    return false;
  }

  void buildResult(int last, const Shot& shot, FrontEndResult& res) const {
    std::vector<int> chain;
    for (int i = last; i >= 0; i = pool_[i].parent) chain.push_back(i);
    std::reverse(chain.begin(), chain.end());
    const auto waypoint = kinodynamicWaypoint;
    double t = 0.0, length = 0.0;
    for (std::size_t k = 0; k < chain.size(); ++k) {
      const AStarNode& n = pool_[chain[k]];
      if (k > 0 && n.macro >= 0) {
        // Passage edge: the shot sampled every output_dt up to the entry, then the segment.
        const AStarNode& parent = pool_[n.parent];
        const MacroEdge& mc = macros_[static_cast<std::size_t>(n.macro)];
        const int pieces = std::max(1, static_cast<int>(std::ceil(mc.shot.T / cfg_.outputDt - 1e-9)));
        Eigen::Vector3d prev = parent.p.head<3>();
        for (int i = 1; i <= pieces * 8; ++i) {
          const double s = mc.shot.T * i / (pieces * 8);
          const Vec4 x = parent.p + parent.v * s + mc.shot.c2 * s * s + mc.shot.c3 * s * s * s;
          length += (x.head<3>() - prev).norm();
          prev = x.head<3>();
          if (i % 8 != 0) continue;
          const Vec4 v = parent.v + 2.0 * mc.shot.c2 * s + 3.0 * mc.shot.c3 * s * s;
          res.waypoints.push_back(i == pieces * 8 ? waypoint(t + mc.shot.T, mc.entry, mc.entryVel)
                                                  : waypoint(t + s, x, v));
        }
        t += mc.shot.T;
        const int segPieces = std::max(1, static_cast<int>(std::ceil(mc.segmentT / cfg_.outputDt - 1e-9)));
        for (int i = 1; i < segPieces; ++i) {
          const double s = mc.segmentT * i / segPieces;
          res.waypoints.push_back(waypoint(t + s, mc.entry + mc.entryVel * s, mc.entryVel));
        }
        length += (n.p - mc.entry).head<3>().norm();
        t += mc.segmentT;
        res.waypoints.push_back(waypoint(t, n.p, n.v));
        continue;
      }
      if (k > 0) {
        const AStarNode& parent = pool_[n.parent];
        t += n.duration;
        Eigen::Vector3d prev = parent.p.head<3>();
        for (int i = 1; i <= 8; ++i) {
          const double s = n.duration * i / 8;
          const Eigen::Vector3d q = (parent.p + parent.v * s + 0.5 * n.input * s * s).head<3>();
          length += (q - prev).norm();
          prev = q;
        }
      }
      res.waypoints.push_back(waypoint(t, n.p, n.v));
    }
    const AStarNode& n = pool_[last];
    const int pieces = std::max(1, static_cast<int>(std::ceil(shot.T / cfg_.outputDt - 1e-9)));
    Eigen::Vector3d prev = n.p.head<3>();
    for (int i = 1; i <= pieces * 8; ++i) {
      const double s = shot.T * i / (pieces * 8);
      const Vec4 x = n.p + n.v * s + shot.c2 * s * s + shot.c3 * s * s * s;
      length += (x.head<3>() - prev).norm();
      prev = x.head<3>();
      if (i % 8 != 0) continue;
      const Vec4 v = n.v + 2.0 * shot.c2 * s + 3.0 * shot.c3 * s * s;
      res.waypoints.push_back(i == pieces * 8 ? waypoint(t + shot.T, goal_, Vec4::Zero())
                                              : waypoint(t + s, x, v));
    }
    res.stats.cost = n.g + shot.cost;
    res.stats.pathLength = length;
  }

  const KinodynamicAStarConfig& cfg_;
  const PlanningProblem& pb_;
  const ShapeClearance& clr_;  // exact values (passage centring)
  ShapeClearance sweepClr_;    // lower skip margin: primitive, shot and state checks
  AStarNodePool pool_;
  std::vector<double> clearance_;  // clearance of each node's state, parallel to the pool
  BodyExtent extent_;
  double rLo_ = 0.0, rHi_ = 0.0, rMax_ = 0.0;
  Bounds bounds_;
  std::vector<Eigen::Vector3d> controls_;
  std::vector<double> radiusAccLevels_, radiusCtl_;
  bool fixedRadius_ = false;
  std::vector<double> taus_, initTaus_;
  Vec4 goal_ = Vec4::Zero();
  std::size_t expanded_ = 0;
  GuideDistanceField guide_;
  bool useGuide_ = false;
  std::vector<NarrowPassage> passages_;
  std::vector<int> attempts_;
  std::vector<MacroEdge> macros_;
  double bestDistance_ = 0.0;
  std::size_t sinceProgress_ = 0;
};

}  // namespace

KinodynamicAStar::KinodynamicAStar(KinodynamicAStarConfig config, std::string name)
    : config_(config), name_(std::move(name)) {}

FrontEndResult KinodynamicAStar::plan(const PlanningProblem& problem) {
  if (!problem.collision.clearance || !problem.scene || !problem.robot)
    throw InputError(name_, "the planning problem has no collision models, scene or robot");
  const auto t0 = Clock::now();
  FrontEndResult res;
  const bool fixedSize = problem.upperRadius() - problem.lowerRadius() < 1e-9;
  const int stall = fixedSize ? config_.guideAfterExpansionsFixedSize : config_.guideAfterExpansions;
  const bool staged = config_.guideHeuristic && stall > 0;
  if (staged) {
    // Stage 1: the plain OBVP heuristic until it stalls; easy queries (open fields) never pay
    // for the guide field. Stage 2 (only if it stalled): a fresh search with the guide.
    Search plain(config_, problem, false, static_cast<std::size_t>(stall), problem.timeBudgetS);
    res = plain.run();
    if (!plain.capped()) {
      res.frontend = name_;
      return res;
    }
  }
  const std::size_t stage1 = res.stats.expandedNodes;
  const double left = problem.timeBudgetS - std::chrono::duration<double>(Clock::now() - t0).count();
  Search search(config_, problem, true, 0, std::max(0.0, left));
  res = search.run();
  res.stats.expandedNodes += stage1;
  res.stats.wallTimeS = std::chrono::duration<double>(Clock::now() - t0).count();
  res.frontend = name_;
  return res;
}

}  // namespace morphplan
