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
  WarmStart ws = makeWarmStart(result, options);
  const auto& w = result.waypoints;
  if (pins.empty() || w.size() < 2) return ws;
  const std::size_t n = w.size();
  std::vector<double> arc(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) arc[i] = arc[i - 1] + (w[i].p - w[i - 1].p).norm();
  // The warm start's own clock (makeWarmStart): front-end times when they increase, else arc
  // length at the fallback speed.
  bool timesUsable = true;
  for (std::size_t i = 1; i < n; ++i)
    if (!(w[i].t > w[i - 1].t) || !std::isfinite(w[i].t)) timesUsable = false;
  const double speed = std::max(1e-3, options.fallbackSpeed);
  for (const PathPin& pin : pins) {
    const PathPlace place = placeOf(w, arc, pin);
    const double t = timesUsable ? place.point.t - w[0].t : place.arc / speed;
    // The piece [t0, t1] that contains the pin's time: split it there, or where the pin is
    // within a quarter piece of an interior waypoint, that waypoint becomes the pin (no piece
    // shorter than a quarter of its neighbours).
    const int m = static_cast<int>(ws.durations.size());
    double t0 = 0.0;
    int k = 0;
    while (k + 1 < m && t0 + ws.durations(k) < t) t0 += ws.durations(k++);
    const double d = ws.durations(k), u = (t - t0) / d;
    const Eigen::Vector4d q = (Eigen::Vector4d() << pin.position, pin.radius).finished();
    int index = -1;
    if (u < 0.25 && k > 0) {
      index = k - 1;
    } else if (u > 0.75 && k + 1 < m) {
      index = k;
    } else if (u >= 0.25 && u <= 0.75) {
      Eigen::Matrix4Xd waypoints(4, m);
      waypoints << ws.waypoints.leftCols(k), q, ws.waypoints.rightCols(m - 1 - k);
      Eigen::VectorXd durations(m + 1);
      durations << ws.durations.head(k), u * d, (1.0 - u) * d, ws.durations.tail(m - 1 - k);
      ws.waypoints = waypoints;
      ws.durations = durations;
      for (int& i : pinned) i += i >= k ? 1 : 0;
      index = k;
    }
    if (index < 0 || std::find(pinned.begin(), pinned.end(), index) != pinned.end()) continue;
    ws.waypoints.col(index) = q;
    pinned.push_back(index);
  }
  std::sort(pinned.begin(), pinned.end());
  return ws;
}

}  // namespace morphplan
