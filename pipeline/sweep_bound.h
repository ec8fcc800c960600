#pragma once
// How far any point of the body can move between two checked poses of a trajectory. The
// verifier checks poses at discrete times; this bound is what makes its verdict hold for the
// whole interval between them: over [t0, t0 + tau] every body point stays within the bound of
// the body at t0, so the body at t0 grown by the bound contains every body in between (the
// containment grouped_collision_search.h relies on), and one FCL query of that grown body
// clears the whole interval.
//
// The bound is rigorous for one polynomial piece (degree <= 5, so the Taylor expansion at t0 is
// exact and each term is bounded by its norm):
//   translation  |p(t) - p0| <= sum_k |p0^(k)| tau^k / k!,      k = 1..5
//   radius       r(t) - r0   <= sum_k |r0^(k)| tau^k / k!
//   attitude     ||R(t) - R0||_F <= sqrt(2) theta,  theta <= tau * max|omega|,
// with the body rates of the flatness map (core/flatness.h, constant yaw): |omega_xy| = |dz_B/dt|
// <= |jerk| / |a + g| and |omega_z| <= |omega_xy| |x_C . z_B| / |z_B x x_C|, each factor bounded
// over the interval from the Taylor bounds of jerk and of a + g. Where the thrust could vanish or
// turn towards the heading within the interval the bound is infinite (no such interval verifies).
#include <array>

#include "core/trajectory.h"

namespace morphplan {

/** Geometry of the body for the attitude term. */
struct SweptBody {
  /** Half the cylinder height, m. */
  double halfHeight = 0.0;
  /** Largest distance of a payload point from the body origin, m (0 without payload). */
  double payloadRadius = 0.0;
};

/** Bound, m, on how far any body point moves over local times [s0, s0 + tau] of `piece` from
 *  where it is at s0 (attitude from the acceleration at constant `yaw`); +inf where the bound
 *  does not hold (see above). @param tau >= 0. */
double sweptDistanceBound(const TrajectoryPiece& piece, double s0, double tau, double yaw,
                          const SweptBody& body);

/** Derivatives 0..5 of `piece` at local time s (the same Horner chains as
 *  PiecewiseTrajectory::evaluate, so the same bits). */
std::array<Eigen::Vector4d, 6> pieceDerivatives(const TrajectoryPiece& piece, double s);

/** sweptDistanceBound from the derivatives 0..5 at s0 (pieceDerivatives), for a caller that has
 *  them already (the verifier's sampler). */
double sweptDistanceBound(const std::array<Eigen::Vector4d, 6>& derivativesAtS0, double tau, double yaw,
                          const SweptBody& body);

/** Where global time t is for the sweep bound: the piece of the interval that starts at t (at, or
 *  a rounding error before, a piece's end, the next piece, at a local time a rounding error below
 *  0 where its polynomial is just as exact) and the time left in it. */
struct PieceTime {
  /** Index of the piece. */
  std::size_t piece = 0;
  /** Local time in it and the time left to its end, s. */
  double local = 0.0, remaining = 0.0;
};

/** The PieceTime of global time t on a non-empty trajectory. */
PieceTime pieceTimeAt(const PiecewiseTrajectory& trajectory, double t);

}  // namespace morphplan
