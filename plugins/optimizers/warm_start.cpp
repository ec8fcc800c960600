#include "plugins/optimizers/warm_start.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/errors.h"

namespace morphplan {

WarmStart makeWarmStart(const FrontEndResult& result, const WarmStartOptions& options) {
  const auto& w = result.waypoints;
  if (w.size() < 2)
    throw InputError("optimizer warm start", "the front-end path has fewer than two waypoints");
  const std::size_t n = w.size();
  std::vector<double> arc(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) arc[i] = arc[i - 1] + (w[i].p - w[i - 1].p).norm();
  const double length = arc.back();

  bool timesUsable = true;
  for (std::size_t i = 1; i < n; ++i)
    if (!(w[i].t > w[i - 1].t) || !std::isfinite(w[i].t)) timesUsable = false;
  std::vector<double> times(n);
  const double speed = std::max(1e-3, options.fallbackSpeed);
  for (std::size_t i = 0; i < n; ++i) times[i] = timesUsable ? w[i].t - w[0].t : arc[i] / speed;
  if (!timesUsable) {
    // Coincident points (zero-length segments) still need increasing times.
    for (std::size_t i = 1; i < n; ++i) times[i] = std::max(times[i], times[i - 1] + 1e-3);
  }
  const bool hermite =
      timesUsable && std::all_of(w.begin(), w.end(), [](const Waypoint& x) { return x.hasVelocity; });

  const int pieces =
      std::clamp(static_cast<int>(std::ceil(length / std::max(1e-3, options.pieceLength))),
                 std::max(1, options.minPieces), std::max(options.minPieces, options.maxPieces));
  const double total = std::max(times.back(), 1e-2);
  WarmStart ws;
  ws.durations = Eigen::VectorXd::Constant(pieces, total / pieces);
  ws.waypoints.resize(4, pieces - 1);
  std::size_t seg = 0;
  for (int k = 1; k < pieces; ++k) {
    const double t = total * k / pieces;
    while (seg + 2 < n && times[seg + 1] < t) ++seg;
    const double t0 = times[seg], t1 = times[seg + 1], h = t1 - t0;
    const double u = std::clamp((t - t0) / h, 0.0, 1.0);
    Eigen::Vector4d a, b;
    a << w[seg].p, w[seg].r;
    b << w[seg + 1].p, w[seg + 1].r;
    Eigen::Vector4d q = (1.0 - u) * a + u * b;
    if (hermite) {
      Eigen::Vector4d va, vb;
      va << w[seg].v, w[seg].vr;
      vb << w[seg + 1].v, w[seg + 1].vr;
      const double u2 = u * u, u3 = u2 * u;
      q = (2 * u3 - 3 * u2 + 1) * a + (u3 - 2 * u2 + u) * h * va + (-2 * u3 + 3 * u2) * b +
          (u3 - u2) * h * vb;
    }
    ws.waypoints.col(k - 1) = q;
  }
  return ws;
}

namespace {

/** Where a pin sits on the front-end polyline. */
struct PathPlace {
  double arc = 0.0;
  Waypoint point;
};

// The nearest point of the polyline to the pin, with its arc length and interpolated time and
// velocities; position and radius are the pin's own.
PathPlace placeOf(const std::vector<Waypoint>& w, const std::vector<double>& arc, const PathPin& pin) {
  PathPlace best;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const Eigen::Vector3d d = w[i + 1].p - w[i].p;
    const double len2 = d.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((pin.position - w[i].p).dot(d) / len2, 0.0, 1.0) : 0.0;
    const double distance = (w[i].p + u * d - pin.position).norm();
    if (distance >= bestDistance) continue;
    bestDistance = distance;
    best.arc = arc[i] + u * (arc[i + 1] - arc[i]);
    best.point.t = w[i].t + u * (w[i + 1].t - w[i].t);
    best.point.v = w[i].v + u * (w[i + 1].v - w[i].v);
    best.point.vr = w[i].vr + u * (w[i + 1].vr - w[i].vr);
    best.point.hasVelocity = w[i].hasVelocity && w[i + 1].hasVelocity;
  }
  best.point.p = pin.position;
  best.point.r = pin.radius;
  return best;
}

}  // namespace

WarmStart makePinnedWarmStart(const FrontEndResult& result, const WarmStartOptions& options,
                              const std::vector<PathPin>& pins, std::vector<int>& pinned) {
  pinned.clear();
  const auto& w = result.waypoints;
  if (pins.empty() || w.size() < 2) return makeWarmStart(result, options);
  std::vector<double> arc(w.size(), 0.0);
  for (std::size_t i = 1; i < w.size(); ++i) arc[i] = arc[i - 1] + (w[i].p - w[i - 1].p).norm();
  const double tolerance = 1e-3;
  std::vector<PathPlace> places;
  for (const PathPin& pin : pins) places.push_back(placeOf(w, arc, pin));
  std::sort(places.begin(), places.end(),
            [](const PathPlace& a, const PathPlace& b) { return a.arc < b.arc; });
  std::vector<PathPlace> kept;
  for (const PathPlace& p : places)
    if (p.arc > tolerance && p.arc < arc.back() - tolerance &&
        (kept.empty() || p.arc > kept.back().arc + tolerance))
      kept.push_back(p);
  if (kept.empty()) return makeWarmStart(result, options);

  // The parts between consecutive places: the front-end's own waypoints strictly between them,
  // bracketed by the places' points.
  WarmStartOptions partOptions = options;
  partOptions.minPieces = 1;
  std::vector<Eigen::Vector4d> waypoints;
  std::vector<double> durations;
  std::size_t next = 1;
  Waypoint from = w.front();
  for (std::size_t k = 0; k <= kept.size(); ++k) {
    const bool last = k == kept.size();
    const double until = last ? std::numeric_limits<double>::infinity() : kept[k].arc - 1e-9;
    FrontEndResult part = result;
    part.waypoints = {from};
    while (next + 1 < w.size() && arc[next] < until) part.waypoints.push_back(w[next++]);
    if (last) {
      part.waypoints.push_back(w.back());
    } else {
      part.waypoints.push_back(kept[k].point);
      // Waypoints the place passed over (within 1 nm of it) are dropped with it.
      while (next + 1 < w.size() && arc[next] <= kept[k].arc + 1e-9) ++next;
    }
    const WarmStart ws = makeWarmStart(part, partOptions);
    for (Eigen::Index i = 0; i < ws.waypoints.cols(); ++i) waypoints.push_back(ws.waypoints.col(i));
    for (Eigen::Index i = 0; i < ws.durations.size(); ++i) durations.push_back(ws.durations(i));
    if (!last) {
      pinned.push_back(static_cast<int>(waypoints.size()));
      waypoints.push_back((Eigen::Vector4d() << kept[k].point.p, kept[k].point.r).finished());
      from = kept[k].point;
    }
  }
  WarmStart out;
  out.waypoints.resize(4, static_cast<Eigen::Index>(waypoints.size()));
  for (std::size_t i = 0; i < waypoints.size(); ++i)
    out.waypoints.col(static_cast<Eigen::Index>(i)) = waypoints[i];
  out.durations =
      Eigen::Map<const Eigen::VectorXd>(durations.data(), static_cast<Eigen::Index>(durations.size()));
  return out;
}

}  // namespace morphplan
