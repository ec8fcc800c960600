#include "plugins/frontends/narrow_passage.h"

#include <algorithm>
#include <cmath>

namespace morphplan {

namespace {

Eigen::Vector3d project(const Eigen::Vector3d& v, const Eigen::Vector3d& axis) {
  return v - axis * axis.dot(v);
}

// Best body-centre distance on a small grid across the axis around p: a start for the ascent
// that is not stuck on the flat field inside a thin obstacle.
void coarseCentre(const DistanceField& field, Eigen::Vector3d& p, const Eigen::Vector3d& axis,
                  double halfWidth) {
  Eigen::Vector3d u = axis.unitOrthogonal(), w = axis.cross(u);
  const int n = 8;
  Eigen::Vector3d best = p;
  double bestD = field.distance(p);
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j) {
      const Eigen::Vector3d q = p + (halfWidth * i / n) * u + (halfWidth * j / n) * w;
      const double d = field.distance(q);
      if (d > bestD) {
        bestD = d;
        best = q;
      }
    }
  p = best;
}

}  // namespace

double centreInPlane(const ShapeClearance& clearance, const StateClearanceFn& stateClearance,
                     Eigen::Vector3d& p, const Eigen::Vector3d& axis, double r) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  double c = stateClearance(p, r);
  double s = 0.02;
  for (int it = 0; it < 60 && s > 3e-4; ++it) {
    const ClearanceResult ev = clearance.evaluate(p, r, I);
    Eigen::Vector3d g = project(ev.dPosition, axis);
    const double gn = g.norm();
    if (gn < 1e-9) break;
    const Eigen::Vector3d q = p + (s / gn) * g;
    const double cq = stateClearance(q, r);
    if (cq > c) {
      p = q;
      c = cq;
      s = std::min(0.05, s * 1.5);
    } else {
      s *= 0.5;
    }
  }
  return c;
}

namespace {

// A straight passage along `axis` through (about) c: centred, marched both ways to where the
// full-size body is free again, with its largest radius; radius < 0 when not traversable.
struct Candidate {
  Eigen::Vector3d c, axis;
  double ends[2] = {0.0, 0.0};
  double radius = -1.0;
  std::vector<Eigen::Vector3d> samples;
};

// One findNarrowPassages run: the resampled descent path, its tight stretches, and per stretch
// the best straight candidate over a few seeds and axes.
class PassageFinder {
 public:
  PassageFinder(const GuideDistanceField& guide, const ShapeClearance& clearance,
                const StateClearanceFn& stateClearance, const Eigen::Vector3d& start,
                const Eigen::Vector3d& goal, const NarrowPassageOptions& o)
      : guide_(guide),
        clearance_(clearance),
        field_(clearance.field()),
        stateClearance_(stateClearance),
        start_(start),
        goal_(goal),
        o_(o),
        // A fixed radius cannot shrink: its passages are the places it fits only within a window
        // of a few centimetres, which the lattice rarely hits.
        fixed_(o.rHi - o.rLo < 1e-9),
        endSlack_(fixed_ ? o.fixedSlack : o.freeSlack),
        tight_(o.rHi + o.margin + (fixed_ ? o.fixedSlack : 0.0)) {}

  std::vector<NarrowPassage> run(std::vector<Eigen::Vector3d>* blocked) {
    std::vector<NarrowPassage> out;
    const std::vector<Eigen::Vector3d> coarse = guide_.descentPath(start_);
    if (coarse.size() < 3) return out;
    resample(coarse);
    const int n = static_cast<int>(path_.size());
    int k = 0;
    while (k < n) {
      if (!(dist(k) < tight_)) {
        ++k;
        continue;
      }
      int a = k, b = k;
      // Merge tight samples separated by at most 0.3 m.
      for (int j = k + 1; j < n && j <= b + 3; ++j)
        if (dist(j) < tight_) b = j;
      k = b + 1;
      if (a < 3 || b > n - 4) continue;  // touches the start or the goal
      const Eigen::Vector3d before = point(std::max(0, a - 5));
      const Eigen::Vector3d after = point(std::min(n - 1, b + 5));
      const Eigen::Vector3d travel = (after - before).normalized();
      const Candidate best = bestCandidate(seeds(a, b), axesAround(travel), travel);
      // Not traversable straight, or not narrow for the full-size body after all (the lattice copes).
      if (!threads(best.radius)) {
        if (blocked && best.radius < o_.rLo) blocked->push_back(tightest(a, b));
        continue;
      }
      const Eigen::Vector3d entry = best.c - best.ends[1] * best.axis,
                            exit = best.c + best.ends[0] * best.axis;
      if ((entry - start_).norm() < 0.3 || (exit - goal_).norm() < 0.3) continue;
      NarrowPassage p;
      p.entry = entry;
      p.exit = exit;
      p.axis = best.axis;
      p.centre = best.c;
      p.radius = best.radius;
      p.minClearance = 1e9;
      for (const Eigen::Vector3d& q : best.samples)
        p.minClearance = std::min(p.minClearance, stateClearance_(q, best.radius));
      p.guideDistance = guide_.distance(entry);
      out.push_back(p);
    }
    return out;
  }

 private:
  double dist(int k) const { return dist_[static_cast<std::size_t>(k)]; }
  // The sample of [a, b] nearest an obstacle.
  const Eigen::Vector3d& tightest(int a, int b) const {
    int t = a;
    for (int j = a + 1; j <= b; ++j)
      if (dist(j) < dist(t)) t = j;
    return point(t);
  }
  const Eigen::Vector3d& point(int k) const { return path_[static_cast<std::size_t>(k)]; }

  // The descent polyline resampled every 0.1 m, with the body-centre distance of each sample; a
  // sample is tight where that is below rHi + margin (the full-size body cannot be there; fixed
  // radius: + fixedSlack).
  void resample(const std::vector<Eigen::Vector3d>& coarse) {
    path_.push_back(start_);
    vertex_.push_back(0);
    for (std::size_t i = 1; i < coarse.size(); ++i) {
      const Eigen::Vector3d& p0 = i == 1 ? start_ : coarse[i - 1];
      const Eigen::Vector3d& p1 = i + 1 == coarse.size() ? goal_ : coarse[i];
      const int pieces = std::max(1, static_cast<int>(std::ceil((p1 - p0).norm() / 0.1)));
      for (int k = 1; k <= pieces; ++k) {
        path_.push_back(p0 + (p1 - p0) * (static_cast<double>(k) / pieces));
        vertex_.push_back(k == pieces && i + 1 < coarse.size());
      }
    }
    dist_.resize(path_.size());
    for (std::size_t k = 0; k < path_.size(); ++k) dist_[k] = field_.distance(path_[k]);
  }

  // Seeds of the stretch [a, b]: the descent points around it (each lies among a block's open
  // cells; the straight pieces between them may cut corners through the obstacle) and the
  // tightest sample.
  std::vector<int> seeds(int a, int b) const {
    const int n = static_cast<int>(path_.size());
    std::vector<int> out;
    for (int j = std::max(0, a - 1); j <= std::min(n - 1, b + 1); ++j)
      if (vertex_[static_cast<std::size_t>(j)]) out.push_back(j);
    int m = a;
    for (int j = a; j <= b; ++j)
      if (dist(j) < dist(m)) m = j;
    out.push_back(m);
    return out;
  }

  // The path direction, then the lattice directions near it (closest first).
  static std::vector<Eigen::Vector3d> axesAround(const Eigen::Vector3d& travel) {
    std::vector<Eigen::Vector3d> axes{travel};
    std::vector<std::pair<double, Eigen::Vector3d>> dirs;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const Eigen::Vector3d v = Eigen::Vector3d(dx, dy, dz).normalized();
          if (dx == 0 && dy == 0 && dz == 0) continue;
          const double dot = v.dot(travel);
          if (dot > 0.5 && (v - travel).norm() > 1e-6) dirs.emplace_back(-dot, v);
        }
    std::sort(dirs.begin(), dirs.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    for (const auto& dv : dirs) axes.push_back(dv.second);
    return axes;
  }

  // Order of candidates: passages that need shrinking by their radius (roomiest first), then
  // ones the full-size body fits, then untraversable ones.
  double score(double r) const {
    if (fixed_) return r >= o_.rLo ? r : -1.0;
    return r >= o_.rLo && r < o_.rHi ? r : (r >= o_.rHi ? -0.5 : -1.0);
  }
  bool threads(double r) const { return fixed_ ? r >= o_.rLo : r >= o_.rLo && r < o_.rHi; }

  // Over the seeds (until one threads), each axis centred from its own plane: the roomiest
  // candidate that still needs shrinking; the path direction refined by the field gradients.
  Candidate bestCandidate(const std::vector<int>& seedPoints, const std::vector<Eigen::Vector3d>& axes,
                          const Eigen::Vector3d& travel) const {
    Candidate best;
    for (const int seed : seedPoints) {
      for (std::size_t ai = 0; ai < axes.size(); ++ai) {
        Eigen::Vector3d c0 = point(seed);
        coarseCentre(field_, c0, axes[ai], 1.25 * guide_.resolution());
        // The full-size body fits at the best point across this axis: nothing to thread here.
        if (stateClearance_(c0, o_.rHi) >= o_.margin + endSlack_) continue;
        Candidate cand = attempt(c0, axes[ai]);
        if (ai == 0 && cand.radius >= 0.0) cand = refined(cand, travel);
        // Keep the roomiest passage that still needs shrinking.
        if (score(cand.radius) > score(best.radius)) best = cand;
      }
      if (threads(best.radius)) break;
    }
    return best;
  }

  Candidate attempt(Eigen::Vector3d c, const Eigen::Vector3d& axis) const {
    Candidate cand;
    centreInPlane(clearance_, stateClearance_, c, axis, o_.rLo);
    cand.c = c;
    cand.axis = axis;
    if (!(stateClearance_(c, o_.rLo) >= o_.margin + o_.slack)) return cand;
    cand.samples.push_back(c);
    for (int side = 0; side < 2; ++side) {
      const double sign = side == 0 ? 1.0 : -1.0;
      double s = 0.0;
      while (true) {
        s += o_.step;
        const Eigen::Vector3d q = c + sign * s * axis;
        if (stateClearance_(q, o_.rLo) < o_.margin + o_.slack) return cand;
        cand.samples.push_back(q);
        if (stateClearance_(q, o_.rHi) >= o_.margin + endSlack_ || s >= o_.maxHalfLength) break;
      }
      cand.ends[side] = s;
    }
    cand.radius = largestRadius(cand.samples);
    return cand;
  }

  // Largest radius keeping margin + slack at every sample (clearance falls with r, at most
  // 1:1, so samples clear by more than the radius range never limit it).
  double largestRadius(const std::vector<Eigen::Vector3d>& samples) const {
    std::vector<Eigen::Vector3d> active;
    for (const Eigen::Vector3d& q : samples)
      if (stateClearance_(q, o_.rLo) < o_.margin + o_.slack + (o_.rHi - o_.rLo) + 0.01) active.push_back(q);
    auto fits = [&](double r) {
      for (const Eigen::Vector3d& q : active)
        if (stateClearance_(q, r) < o_.margin + o_.slack) return false;
      return true;
    };
    double lo = o_.rLo, hi = o_.rHi;
    if (fits(hi)) return hi;
    for (int it = 0; it < 10; ++it) {
      const double mid = 0.5 * (lo + hi);
      (fits(mid) ? lo : hi) = mid;
    }
    return lo;
  }

  // The path-direction candidate re-aimed along the difference of the field gradients beyond
  // both ends of its tight part (it cancels the lateral parts of a symmetric passage).
  Candidate refined(const Candidate& first, const Eigen::Vector3d& travel) const {
    Candidate best = first;
    double sp = 0.0, sm = 0.0;
    for (int side = 0; side < 2; ++side) {
      const double sign = side == 0 ? 1.0 : -1.0;
      double s = 0.0;
      while (s < o_.maxHalfLength &&
             stateClearance_(first.c + sign * s * first.axis, o_.rHi) < o_.margin + endSlack_)
        s += o_.step;
      (side == 0 ? sp : sm) = s;
    }
    const Eigen::Vector3d mid = first.c + 0.5 * (sp - sm) * first.axis;
    const double off = 0.5 * (sp + sm) + 0.1;
    Eigen::Vector3d gp, gm;
    field_.distance(mid + off * first.axis, gp);
    field_.distance(mid - off * first.axis, gm);
    const Eigen::Vector3d d = gp - gm;
    if (d.norm() > 1e-6 && d.normalized().dot(travel) >= 0.5 && (d.normalized() - first.axis).norm() > 1e-3) {
      const Candidate alt = attempt(mid, d.normalized());
      if (score(alt.radius) > score(best.radius)) best = alt;
    }
    return best;
  }

  const GuideDistanceField& guide_;
  const ShapeClearance& clearance_;
  const DistanceField& field_;
  const StateClearanceFn& stateClearance_;
  const Eigen::Vector3d start_, goal_;
  const NarrowPassageOptions& o_;
  const bool fixed_;
  const double endSlack_, tight_;
  std::vector<Eigen::Vector3d> path_;
  std::vector<char> vertex_;  // the sample is a descent point (the mean of a block's open cells)
  std::vector<double> dist_;
};

}  // namespace

std::vector<NarrowPassage> findNarrowPassages(const GuideDistanceField& guide,
                                              const ShapeClearance& clearance,
                                              const StateClearanceFn& stateClearance,
                                              const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                                              const NarrowPassageOptions& o,
                                              std::vector<Eigen::Vector3d>* blocked) {
  if (!guide.valid() || o.rHi < o.rLo) return {};
  return PassageFinder(guide, clearance, stateClearance, start, goal, o).run(blocked);
}

}  // namespace morphplan
