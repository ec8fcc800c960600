#include "plugins/frontends/astar_shots.h"

#include <algorithm>
#include <utility>

#include "plugins/frontends/kinodynamic_heuristic.h"

namespace morphplan {

using Vec4 = Eigen::Vector4d;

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

AStarShots::AStarShots(const KinodynamicAStarConfig& config, const PlanningProblem& problem,
                       const AStarMotionChecker& checker)
    : cfg_(config),
      pb_(problem),
      checker_(checker),
      rLo_(problem.lowerRadius()),
      rHi_(problem.upperRadius()),
      rMax_(problem.robot->maxRadius()) {}

bool AStarShots::toGoal(const AStarNode& n, double startClr, const Vec4& goal, CubicShot& out) const {
  // OBVP to the goal over durations the speed bounds allow (admissible, and far more informed
  // than the unconstrained optimum over long distances, whose cost only grows like sqrt(d)).
  const ObvpSolution sol = solveObvp(n.p, n.v, goal, cfg_.wTime,
                                     minimumDuration(n.p, goal, pb_.limits.maxVel, pb_.limits.maxRadiusRate));
  if (sol.duration <= 0.0) return false;
  static const double kScales[] = {1.0, 1.3, 1.7, 2.2, 3.0};
  for (const double scale : kScales) {
    const double T = sol.duration * scale;
    if (!shotWithinLimits(n.p, n.v, goal, T, pb_.limits, rLo_, rHi_)) continue;
    Vec4 c2, c3;
    obvpCoefficients(n.p, n.v, goal, Vec4::Zero(), T, c2, c3);
    if (!checker_.cubicFree(n.p, n.v, c2, c3, T, startClr)) continue;
    out.T = T;
    out.c2 = c2;
    out.c3 = c3;
    double effort = 0.0;
    for (int k = 0; k < 4; ++k) effort += obvpAxisEffort(n.p[k], n.v[k], goal[k], 0.0, T);
    const double reg = cubicRadiusIntegral(n.p[3], n.v[3], c2[3], c3[3], T, rMax_);
    out.cost = effort + cfg_.radiusWeight * reg + cfg_.wTime * T;
    return true;
  }
  return false;
}

bool AStarShots::toPassageEntry(const AStarNode& n, double startClr, PassageEdge& edge) const {
  const Vec4& pe = edge.entry;
  const Vec4& ve = edge.entryVel;
  const double tMin = std::max({minimumDuration(n.p, pe, pb_.limits.maxVel, pb_.limits.maxRadiusRate), 1e-3});
  static const double kScales[] = {1.0, 1.25, 1.5, 1.8, 2.2, 2.7, 3.3};
  // Cheapest first by effort + time (the radius term is added only for the accepted one).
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
    if (!checker_.cubicFree(n.p, n.v, c2, c3, T, startClr)) continue;
    edge.shot.T = T;
    edge.shot.c2 = c2;
    edge.shot.c3 = c3;
    edge.shot.cost =
        c.first + cfg_.radiusWeight * cubicRadiusIntegral(n.p[3], n.v[3], c2[3], c3[3], T, rMax_);
    return true;
  }
  return false;
}

}  // namespace morphplan
