#include "plugins/frontends/astar_search.h"

#include <algorithm>
#include <cmath>

#include "plugins/frontends/astar_path_builder.h"
#include "plugins/frontends/kinodynamic_heuristic.h"

namespace morphplan {

using Vec4 = Eigen::Vector4d;
using Clock = std::chrono::steady_clock;

namespace {
/** Scene-time bin of the closed set when there are moving obstacles, s. */
constexpr double kTimeBinS = 0.25;
}  // namespace

AStarSearch::AStarSearch(const KinodynamicAStarConfig& cfg, const PlanningProblem& pb, bool useGuide,
                         std::size_t maxExpansions, double budget)
    : buildGuide_(useGuide && cfg.guideHeuristic),
      maxExpansions_(maxExpansions),
      budget_(budget),
      cfg_(cfg),
      pb_(pb),
      checker_(pb, cfg.checkNum),
      shots_(cfg, pb, checker_),
      timed_(pb),
      pool_(static_cast<std::size_t>(cfg.maxNodes)) {
  rLo_ = pb.lowerRadius();
  rHi_ = pb.upperRadius();
  rMax_ = pb.robot->maxRadius();
  bounds_ = pb.scene->bounds;
  fixedRadius_ = rHi_ - rLo_ < 1e-9;
  buildLattice();
}

FrontEndResult AStarSearch::run() {
  t0_ = Clock::now();
  const Vec4 start(pb_.startPosition.x(), pb_.startPosition.y(), pb_.startPosition.z(),
                   std::clamp(pb_.startRadius, rLo_, rHi_));
  const double startClr = checker_.stateClearance(start);
  if (!(startClr >= pb_.safetyMargin) || !(timed_.stateClearance(start, pb_.startTimeS) >= pb_.safetyMargin))
    return finish(PlanStatus::StartInCollision, "the start state violates the safety margin or the bounds");
  if (!resolveGoal())
    return finish(PlanStatus::GoalInCollision, "the goal violates the safety margin or the bounds");
  if (buildGuide_ && pb_.collision.field) buildGuide(start);
  bestDistance_ = (start - goal_).head<3>().norm();
  AStarNode sn;
  sn.p = start;
  // A stitched start moves: v_r is the start radius rate (held radii have none). Primitives are
  // constant-acceleration, so |v| and |v_r| along one are largest at an end: the end checks of
  // tryPrimitive keep every primitive from a start within the limits inside them. The start
  // acceleration cannot be matched by the primitives; the optimizer holds it.
  sn.v << pb_.startVelocity, fixedRadius_ ? 0.0 : pb_.startRadiusRate;
  sn.time = pb_.startTimeS;
  sn.key = keyOf(sn.p, sn.time);
  sn.g = 0.0;
  sn.f = cfg_.lambdaHeu * heuristic(sn.p, sn.v);
  clearance_.push_back(startClr);
  pool_.pushOpen(pool_.add(sn));

  while (true) {
    if ((expanded_ & 15) == 0 && std::chrono::duration<double>(Clock::now() - t0_).count() > budget_)
      return finish(PlanStatus::Timeout, "time budget exhausted");
    const int cur = pool_.popOpen();
    if (cur < 0) return finish(PlanStatus::NoPath, "search space exhausted");
    pool_[cur].closed = true;
    if (!checkedOnExpansion(cur)) continue;
    ++expanded_;
    const double toGoal = (pool_[cur].p.head<3>() - goal_.head<3>()).norm();
    if (toGoal <= cfg_.shotDistance) {
      CubicShot shot;
      if (shots_.toGoal(pool_[cur], clearanceOf(cur), goal_, shot) &&
          timed_.cubicFree(pool_[cur].p, pool_[cur].v, shot.c2, shot.c3, shot.T, pool_[cur].time)) {
        buildAStarPath(pool_, passageEdges_, cur, shot, goal_, cfg_.outputDt, result_);
        return finish(PlanStatus::Success, "");
      }
    }
    if (stalled(toGoal)) {
      capped_ = true;
      return finish(PlanStatus::Timeout, "stalled: no progress towards the goal");
    }
    if (!tryPassages(cur) || !expand(cur))
      return finish(PlanStatus::OutOfNodes, "node pool of " + std::to_string(cfg_.maxNodes) + " exhausted");
  }
}

FrontEndResult AStarSearch::finish(PlanStatus status, const std::string& message) {
  result_.status = status;
  result_.message = message;
  result_.stats.expandedNodes = expanded_;
  result_.stats.wallTimeS = std::chrono::duration<double>(Clock::now() - t0_).count();
  return result_;
}

void AStarSearch::buildLattice() {
  const DynamicLimits& L = pb_.limits;
  const int na = cfg_.accLevels, nr = fixedRadius_ ? 1 : cfg_.radiusAccLevels;
  auto level = [](int i, int n, double max) { return n == 1 ? 0.0 : -max + 2.0 * max * i / (n - 1); };
  for (int ix = 0; ix < na; ++ix)
    for (int iy = 0; iy < na; ++iy)
      for (int iz = 0; iz < na; ++iz) {
        const Eigen::Vector3d a(level(ix, na, L.maxAcc), level(iy, na, L.maxAcc), level(iz, na, L.maxAcc));
        if (a.norm() > L.maxAcc * (1.0 + 1e-9)) continue;
        controls_.push_back(a);
      }
  for (int ir = 0; ir < nr; ++ir) radiusAccLevels_.push_back(level(ir, nr, L.maxRadiusAcc));
  for (int i = 0; i < cfg_.tauLevels; ++i) {
    const double f = cfg_.tauLevels == 1 ? 1.0 : static_cast<double>(i + 1) / cfg_.tauLevels;
    taus_.push_back(cfg_.tauLevels == 1
                        ? cfg_.maxTau
                        : cfg_.minTau + (cfg_.maxTau - cfg_.minTau) * (i) / (cfg_.tauLevels - 1));
    initTaus_.push_back(cfg_.initMaxTau * f);
  }
}

bool AStarSearch::resolveGoal() {
  goal_ = Vec4(pb_.goalPosition.x(), pb_.goalPosition.y(), pb_.goalPosition.z(),
               std::clamp(pb_.goalRadius, rLo_, rHi_));
  if (checker_.stateClearance(goal_) >= pb_.safetyMargin) return true;
  for (double r = goal_[3] - 0.005; r >= rLo_ - 1e-12 && pb_.radiusMode == RadiusMode::Adaptive; r -= 0.005) {
    Vec4 g = goal_;
    g[3] = std::max(r, rLo_);
    if (checker_.stateClearance(g) >= pb_.safetyMargin) {
      goal_ = g;
      return true;
    }
  }
  return false;
}

void AStarSearch::buildGuide(const Vec4& start) {
  GuideCostModel costs;
  if (cfg_.guideRadiusPenalty && !fixedRadius_) {
    costs.penaltyWeight = cfg_.radiusWeight / cfg_.wTime;
    costs.rLo = rLo_;
    costs.rHi = rHi_;
    costs.rMax = rMax_;
    costs.margin = pb_.safetyMargin;
  }
  // Aimed at the start: the guide settles the corridor between the two, and more on demand.
  // The problem's field is fixed for the search, so the repair's rebuilds keep the openness.
  guide_.setKeepOpenness(true);
  auto build = [&] {
    guide_.build(*pb_.collision.field, bounds_, goal_.head<3>(), cfg_.guideResolution,
                 rLo_ + pb_.safetyMargin, cfg_.guideTolerance, costs, Eigen::Vector3d(start.head<3>()));
    // A start the coarse grid cannot connect to the goal leaves the plain OBVP heuristic.
    useGuide_ = guide_.distance(start.head<3>()) >= 0.0;
  };
  build();
  if (!useGuide_ || !cfg_.passages || cfg_.passageAttempts <= 0) {
    if (capOnlyIfRepairable_) maxExpansions_ = 0;
    return;
  }
  if (capOnlyIfRepairable_) {
    std::vector<Eigen::Vector3d> blocked;
    findPassages(start, &blocked);
    if (blocked.empty()) maxExpansions_ = 0;
    return;
  }
  // The guide's repair: a tight stretch of its route that no body passes (a gap its coarse
  // openness test admits) would make the search flood in front of it; close it and route again,
  // a few times, keeping the last guide that still reaches the start.
  std::vector<Eigen::Vector3d> closed;
  for (int round = 0;; ++round) {
    std::vector<Eigen::Vector3d> blocked;
    findPassages(start, round < cfg_.guideRepairs ? &blocked : nullptr);
    if (blocked.empty()) return;
    const std::size_t before = closed.size();
    closed.insert(closed.end(), blocked.begin(), blocked.end());
    guide_.setClosedBlocks(closed);
    build();
    if (!useGuide_) {
      closed.resize(before);
      guide_.setClosedBlocks(closed);
      build();
      findPassages(start, nullptr);
      return;
    }
  }
}

bool AStarSearch::stalled(double toGoal) {
  if (maxExpansions_ == 0) return false;
  if (toGoal < bestDistance_ - 0.5) {
    bestDistance_ = toGoal;
    sinceProgress_ = 0;
    return false;
  }
  return ++sinceProgress_ >= maxExpansions_;
}

bool AStarSearch::checkedOnExpansion(int cur) {
  if (pool_[cur].checked) return true;
  const AStarNode& n = pool_[cur];
  const AStarNode& parent = pool_[n.parent];
  double endClr = 0.0;
  if (!checker_.primitiveFree(parent.p, parent.v, n.input, n.duration, n.v, clearanceOf(n.parent), endClr)) {
    pool_.forget(n.key, cur);
    return false;
  }
  pool_[cur].checked = true;
  clearance_[static_cast<std::size_t>(cur)] = endClr;
  return true;
}

double AStarSearch::heuristic(const Vec4& p, const Vec4& v) const {
  double minT = minimumDuration(p, goal_, pb_.limits.maxVel, pb_.limits.maxRadiusRate);
  if (useGuide_) {
    const double d = guide_.distance(p.head<3>());
    if (d > 0.0) minT = std::max(minT, d / pb_.limits.maxVel);
  }
  return solveObvp(p, v, goal_, cfg_.wTime, minT).cost;
}

std::uint64_t AStarSearch::keyOf(const Vec4& p, double time) const {
  auto cell = [](double x, double lo, double res, double top) {
    return static_cast<std::uint64_t>(std::clamp(std::floor((x - lo) / res), 0.0, top));
  };
  if (timed_.active()) {
    const double res = cfg_.resolution;
    return cell(p.x(), bounds_.min.x(), res, 8191.0) | cell(p.y(), bounds_.min.y(), res, 8191.0) << 13 |
           cell(p.z(), bounds_.min.z(), res, 8191.0) << 26 |
           cell(p[3], rLo_, cfg_.radiusResolution, 255.0) << 39 |
           (timed_.threatened(p, time) ? cell(time, pb_.startTimeS, kTimeBinS, 131070.0) : 131071u) << 47;
  }
  const double top = 65535.0;
  return cell(p.x(), bounds_.min.x(), cfg_.resolution, top) |
         cell(p.y(), bounds_.min.y(), cfg_.resolution, top) << 16 |
         cell(p.z(), bounds_.min.z(), cfg_.resolution, top) << 32 |
         cell(p[3], rLo_, cfg_.radiusResolution, top) << 48;
}

void AStarSearch::radiusControls(const AStarNode& n, double tau, std::vector<double>& out) const {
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

bool AStarSearch::radiusInRange(double r0, double vr0, double ar, double tau) const {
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

bool AStarSearch::place(int existing, const AStarNode& node, double endClr) {
  if (existing >= 0) {
    pool_[existing] = node;
    clearance_[static_cast<std::size_t>(existing)] = endClr;
    pool_.pushOpen(existing);
    return true;
  }
  const int idx = pool_.add(node);
  if (idx < 0) return false;
  clearance_.push_back(endClr);
  pool_.pushOpen(idx);
  return true;
}

bool AStarSearch::expand(int cur) {
  const AStarNode node = pool_[cur];
  const std::vector<double>& taus = node.parent < 0 ? initTaus_ : taus_;
  for (const double tau : taus) {
    radiusControls(node, tau, radiusCtl_);
    for (const double ur : radiusCtl_)
      for (const Eigen::Vector3d& a : controls_)
        if (!tryPrimitive(cur, node, Vec4(a.x(), a.y(), a.z(), ur), tau)) return false;
    // With moving obstacles, the control that stops: from rest, the lattice's zero
    // acceleration then waits in place (a later time bin of the same cell).
    const Eigen::Vector3d stop = -node.v.head<3>() / tau;
    if (timed_.active() && stop.norm() > 1e-9 && stop.norm() <= pb_.limits.maxAcc)
      for (const double ur : radiusCtl_)
        if (!tryPrimitive(cur, node, Vec4(stop.x(), stop.y(), stop.z(), ur), tau)) return false;
  }
  return true;
}

bool AStarSearch::tryPrimitive(int cur, const AStarNode& node, const Vec4& u, double tau) {
  const Vec4 p1 = node.p + node.v * tau + 0.5 * u * tau * tau;
  const Vec4 v1 = node.v + u * tau;
  if (v1.head<3>().norm() > pb_.limits.maxVel || std::abs(v1[3]) > pb_.limits.maxRadiusRate) return true;
  if (!radiusInRange(node.p[3], node.v[3], u[3], tau)) return true;
  const std::uint64_t key = keyOf(p1, node.time + tau);
  if (key == node.key) return true;
  const int existing = pool_.find(key);
  if (existing >= 0 && pool_[existing].closed) return true;
  const double g = node.g + primitiveCost(u, node.p[3], node.v[3], tau, rMax_, cfg_.radiusWeight, cfg_.wTime);
  if (existing >= 0 && g >= pool_[existing].g) return true;
  double endClr = -1.0;
  if (cfg_.lazyCollision) {
    // Lazy: only the end state now (one clearance evaluation); the sweep on expansion.
    if (!checker_.stateFree(p1)) return true;
  } else if (!checker_.primitiveFree(node.p, node.v, u, tau, v1, clearanceOf(cur), endClr)) {
    return true;
  }
  if (!timed_.primitiveFree(node.p, node.v, u, tau, node.time)) return true;
  AStarNode child;
  child.p = p1;
  child.v = v1;
  child.input = u;
  child.duration = tau;
  child.time = node.time + tau;
  child.g = g;
  child.f = g + cfg_.lambdaHeu * heuristic(p1, v1);
  child.parent = cur;
  child.key = key;
  child.checked = !cfg_.lazyCollision;
  return place(existing, child, endClr);
}

void AStarSearch::findPassages(const Vec4& start, std::vector<Eigen::Vector3d>* blocked) {
  NarrowPassageOptions o;
  o.rLo = rLo_;
  o.rHi = rHi_;
  o.margin = pb_.safetyMargin;
  const StateClearanceFn sc = [this](const Eigen::Vector3d& p, double r) {
    return checker_.exactStateClearance(p, r);
  };
  const std::vector<NarrowPassage> found =
      findNarrowPassages(guide_, checker_.exactClearance(), sc, start.head<3>(), goal_.head<3>(), o, blocked);
  const double speed = cfg_.passageSpeedFraction * pb_.limits.maxVel;
  passages_.clear();
  for (const NarrowPassage& p : found) {
    const double len = (p.exit - p.entry).norm();
    if (checker_.segmentFree(p.entry, p.exit, p.radius) && speed > 0.0 && len > 1e-6) passages_.push_back(p);
  }
  attempts_.assign(passages_.size(), 0);
}

bool AStarSearch::tryPassages(int cur) {
  const AStarNode node = pool_[cur];
  const double speed = cfg_.passageSpeedFraction * pb_.limits.maxVel;
  for (std::size_t i = 0; i < passages_.size(); ++i) {
    const NarrowPassage& P = passages_[i];
    if (attempts_[i] >= cfg_.passageAttempts) continue;
    const Eigen::Vector3d toEntry = P.entry - node.p.head<3>();
    if (toEntry.norm() > cfg_.passageShotDistance || P.axis.dot(toEntry) <= 0.05) continue;
    Vec4 exitState;
    exitState << P.exit, P.radius;
    // With moving obstacles the exit's time bin is known only after the shot (recomputed below).
    std::uint64_t key = keyOf(exitState, node.time);
    int existing = pool_.find(key);
    if (existing >= 0 && pool_[existing].closed) continue;
    ++attempts_[i];
    PassageEdge edge;
    edge.entry << P.entry, P.radius;
    edge.entryVel << speed * P.axis, 0.0;
    if (!shots_.toPassageEntry(node, clearanceOf(cur), edge)) continue;
    edge.segmentT = (P.exit - P.entry).norm() / speed;
    if (!timed_.cubicFree(node.p, node.v, edge.shot.c2, edge.shot.c3, edge.shot.T, node.time) ||
        !timed_.segmentFree(edge.entry, edge.entryVel, edge.segmentT, node.time + edge.shot.T))
      continue;
    if (timed_.active()) {
      key = keyOf(exitState, node.time + edge.shot.T + edge.segmentT);
      existing = pool_.find(key);
      if (existing >= 0 && pool_[existing].closed) continue;
    }
    const double e = (P.radius - rMax_) / rMax_;
    const double g = node.g + edge.shot.cost + (cfg_.radiusWeight * e * e + cfg_.wTime) * edge.segmentT;
    if (existing >= 0 && g >= pool_[existing].g) continue;
    passageEdges_.push_back(edge);
    AStarNode n;
    n.p = exitState;
    n.v = edge.entryVel;
    n.input.setZero();
    n.duration = edge.shot.T + edge.segmentT;
    n.time = node.time + n.duration;
    n.g = g;
    n.f = g + cfg_.lambdaHeu * heuristic(exitState, edge.entryVel);
    n.parent = cur;
    n.key = key;
    n.checked = true;
    n.macro = static_cast<int>(passageEdges_.size() - 1);
    if (!place(existing, n, checker_.stateClearance(exitState))) return false;
  }
  return true;
}

}  // namespace morphplan
