#include "plugins/optimizers/radius_reshape.h"

#include <algorithm>
#include <vector>

#include "plugins/optimizers/polynomial_extrema.h"

namespace morphplan {

RadiusReshape reshapeRadius(MincoObjective& objective, double* x, double lo, double hi, int maxRounds) {
  RadiusReshape out;
  const int m = objective.pieceCount(), n = m - 1;
  if (n < 1) return out;
  double* radii = x + m + 3 * n;
  auto move = [&](int i, double target) {
    const double c = std::clamp(target, lo, hi);
    if (c == radii[i]) return;
    radii[i] = c;
    ++out.moves;
  };
  for (int i = 0; i < n; ++i) move(i, radii[i]);
  for (; out.rounds < maxRounds; ++out.rounds) {
    const PiecewiseTrajectory traj = objective.trajectory(x);
    // Per waypoint, the largest correction any adjacent piece asks for (down for an excess
    // above hi, up for one below lo; a waypoint asked both ways keeps the downward one: a
    // smaller body cannot collide where a larger one did not).
    std::vector<double> down(n, 0.0), up(n, 0.0);
    bool outside = false;
    for (int k = 0; k < m; ++k) {
      const TrajectoryPiece& piece = traj.pieces()[static_cast<std::size_t>(k)];
      const PolynomialRange r = polynomialRange(piece.coefficients.col(3), 0.0, piece.duration);
      for (int i : {k - 1, k}) {
        if (i < 0 || i >= n) continue;
        if (r.max > hi) down[i] = std::max(down[i], r.max - hi);
        if (r.min < lo) up[i] = std::max(up[i], lo - r.min);
      }
      outside = outside || r.max > hi || r.min < lo;
    }
    if (!outside) break;
    const int before = out.moves;
    for (int i = 0; i < n; ++i) {
      if (down[i] > 0.0)
        move(i, radii[i] - down[i]);
      else if (up[i] > 0.0)
        move(i, radii[i] + up[i]);
    }
    if (out.moves == before) break;
  }
  return out;
}

}  // namespace morphplan
