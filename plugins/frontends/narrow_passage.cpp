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

std::vector<NarrowPassage> findNarrowPassages(const GuideDistanceField& guide,
                                              const ShapeClearance& clearance,
                                              const StateClearanceFn& stateClearance,
                                              const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                                              const NarrowPassageOptions& o) {
  std::vector<NarrowPassage> out;
  if (!guide.valid() || o.rHi < o.rLo) return out;
  // A fixed radius cannot shrink: its passages are the places it fits only within a window of
  // a few centimetres, which the lattice rarely hits.
  const bool fixed = o.rHi - o.rLo < 1e-9;
  const double endSlack = fixed ? o.fixedSlack : o.freeSlack;
  const std::vector<Eigen::Vector3d> coarse = guide.descentPath(start);
  if (coarse.size() < 3) return out;
  const DistanceField& field = clearance.field();
  // The descent polyline resampled every 0.1 m; a sample is tight where the body-centre distance
  // is below rHi + margin (the full-size body cannot be there; fixed radius: + fixedSlack).
  std::vector<Eigen::Vector3d> path;
  std::vector<char> vertex;  // the sample is a descent point (the mean of a block's open cells)
  path.push_back(start);
  vertex.push_back(0);
  for (std::size_t i = 1; i < coarse.size(); ++i) {
    const Eigen::Vector3d& p0 = i == 1 ? start : coarse[i - 1];
    const Eigen::Vector3d& p1 = i + 1 == coarse.size() ? goal : coarse[i];
    const int pieces = std::max(1, static_cast<int>(std::ceil((p1 - p0).norm() / 0.1)));
    for (int k = 1; k <= pieces; ++k) {
      path.push_back(p0 + (p1 - p0) * (static_cast<double>(k) / pieces));
      vertex.push_back(k == pieces && i + 1 < coarse.size());
    }
  }
  const int n = static_cast<int>(path.size());
  const double tight = o.rHi + o.margin + (fixed ? o.fixedSlack : 0.0);
  std::vector<double> dist(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k)
    dist[static_cast<std::size_t>(k)] = field.distance(path[static_cast<std::size_t>(k)]);
  int k = 0;
  while (k < n) {
    if (!(dist[static_cast<std::size_t>(k)] < tight)) {
      ++k;
      continue;
    }
    int a = k, b = k;
    // Merge tight samples separated by at most 0.3 m.
    for (int j = k + 1; j < n && j <= b + 3; ++j)
      if (dist[static_cast<std::size_t>(j)] < tight) b = j;
    k = b + 1;
    if (a < 3 || b > n - 4) continue;  // touches the start or the goal
    // Seeds: the descent points around the stretch (each lies among a block's open cells; the
    // straight pieces between them may cut corners through the obstacle) and the tightest sample.
    std::vector<int> seeds;
    for (int j = std::max(0, a - 1); j <= std::min(n - 1, b + 1); ++j)
      if (vertex[static_cast<std::size_t>(j)]) seeds.push_back(j);
    {
      int m = a;
      for (int j = a; j <= b; ++j)
        if (dist[static_cast<std::size_t>(j)] < dist[static_cast<std::size_t>(m)]) m = j;
      seeds.push_back(m);
    }
    const Eigen::Vector3d before = path[static_cast<std::size_t>(std::max(0, a - 5))];
    const Eigen::Vector3d after = path[static_cast<std::size_t>(std::min(n - 1, b + 5))];
    const Eigen::Vector3d travel = (after - before).normalized();
    // A straight passage along `axis` through (about) c: centred, marched both ways to where the
    // full-size body is free again, with its largest radius; radius < 0 when not traversable.
    struct Candidate {
      Eigen::Vector3d c, axis;
      double ends[2] = {0.0, 0.0};
      double radius = -1.0;
      std::vector<Eigen::Vector3d> samples;
    };
    auto attempt = [&](Eigen::Vector3d c, const Eigen::Vector3d& axis) {
      Candidate cand;
      centreInPlane(clearance, stateClearance, c, axis, o.rLo);
      cand.c = c;
      cand.axis = axis;
      if (!(stateClearance(c, o.rLo) >= o.margin + o.slack)) return cand;
      cand.samples.push_back(c);
      for (int side = 0; side < 2; ++side) {
        const double sign = side == 0 ? 1.0 : -1.0;
        double s = 0.0;
        while (true) {
          s += o.step;
          const Eigen::Vector3d q = c + sign * s * axis;
          if (stateClearance(q, o.rLo) < o.margin + o.slack) return cand;
          cand.samples.push_back(q);
          if (stateClearance(q, o.rHi) >= o.margin + endSlack || s >= o.maxHalfLength) break;
        }
        cand.ends[side] = s;
      }
      // Largest radius keeping margin + slack at every sample (clearance falls with r, at most
      // 1:1, so samples clear by more than the radius range never limit it).
      std::vector<Eigen::Vector3d> active;
      for (const Eigen::Vector3d& q : cand.samples)
        if (stateClearance(q, o.rLo) < o.margin + o.slack + (o.rHi - o.rLo) + 0.01) active.push_back(q);
      auto fits = [&](double r) {
        for (const Eigen::Vector3d& q : active)
          if (stateClearance(q, r) < o.margin + o.slack) return false;
        return true;
      };
      double lo = o.rLo, hi = o.rHi;
      if (fits(hi)) {
        cand.radius = hi;
        return cand;
      }
      for (int it = 0; it < 10; ++it) {
        const double mid = 0.5 * (lo + hi);
        (fits(mid) ? lo : hi) = mid;
      }
      cand.radius = lo;
      return cand;
    };
    // Order of candidates: passages that need shrinking by their radius (roomiest first), then
    // ones the full-size body fits, then untraversable ones.
    auto score = [&](double r) {
      if (fixed) return r >= o.rLo ? r : -1.0;
      return r >= o.rLo && r < o.rHi ? r : (r >= o.rHi ? -0.5 : -1.0);
    };
    auto threads = [&](double r) { return fixed ? r >= o.rLo : r >= o.rLo && r < o.rHi; };
    // Along the path direction (refined by the field gradients beyond both ends of the tight
    // part: their difference cancels the lateral parts of a symmetric passage), then along the
    // lattice directions near the path direction, each centred from its own plane.
    auto refined = [&](const Candidate& first) {
      Candidate best = first;
      double sp = 0.0, sm = 0.0;
      for (int side = 0; side < 2; ++side) {
        const double sign = side == 0 ? 1.0 : -1.0;
        double s = 0.0;
        while (s < o.maxHalfLength &&
               stateClearance(first.c + sign * s * first.axis, o.rHi) < o.margin + endSlack)
          s += o.step;
        (side == 0 ? sp : sm) = s;
      }
      const Eigen::Vector3d mid = first.c + 0.5 * (sp - sm) * first.axis;
      const double off = 0.5 * (sp + sm) + 0.1;
      Eigen::Vector3d gp, gm;
      field.distance(mid + off * first.axis, gp);
      field.distance(mid - off * first.axis, gm);
      const Eigen::Vector3d d = gp - gm;
      if (d.norm() > 1e-6 && d.normalized().dot(travel) >= 0.5 &&
          (d.normalized() - first.axis).norm() > 1e-3) {
        const Candidate alt = attempt(mid, d.normalized());
        if (score(alt.radius) > score(best.radius)) best = alt;
      }
      return best;
    };
    std::vector<Eigen::Vector3d> axes{travel};
    {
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
    }
    Candidate best;
    for (const int seed : seeds) {
      for (std::size_t ai = 0; ai < axes.size(); ++ai) {
        Eigen::Vector3d c0 = path[static_cast<std::size_t>(seed)];
        coarseCentre(field, c0, axes[ai], 1.25 * guide.resolution());
        // The full-size body fits at the best point across this axis: nothing to thread here.
        if (stateClearance(c0, o.rHi) >= o.margin + endSlack) continue;
        Candidate cand = attempt(c0, axes[ai]);
        if (ai == 0 && cand.radius >= 0.0) cand = refined(cand);
        // Keep the roomiest passage that still needs shrinking.
        if (score(cand.radius) > score(best.radius)) best = cand;
      }
      if (threads(best.radius)) break;
    }
    // Not traversable straight, or not narrow for the full-size body after all (the lattice copes).
    if (!threads(best.radius)) continue;
    const Eigen::Vector3d axis = best.axis;
    const Eigen::Vector3d c = best.c;
    const std::vector<Eigen::Vector3d>& samples = best.samples;
    const double* ends = best.ends;
    const double lo = best.radius;
    const Eigen::Vector3d entry = c - ends[1] * axis, exit = c + ends[0] * axis;
    if ((entry - start).norm() < 0.3 || (exit - goal).norm() < 0.3) continue;
    NarrowPassage p;
    p.entry = entry;
    p.exit = exit;
    p.axis = axis;
    p.centre = c;
    p.radius = lo;
    p.minClearance = 1e9;
    for (const Eigen::Vector3d& q : samples) p.minClearance = std::min(p.minClearance, stateClearance(q, lo));
    p.guideDistance = guide.distance(entry);
    out.push_back(p);
  }
  return out;
}

}  // namespace morphplan
