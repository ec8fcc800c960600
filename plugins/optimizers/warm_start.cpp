#include "plugins/optimizers/warm_start.h"

#include <algorithm>
#include <cmath>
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

}  // namespace morphplan
