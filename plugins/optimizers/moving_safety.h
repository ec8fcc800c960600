#pragma once
// The MINCO safety term against the scene's moving obstacles (issue 17): the same penalty as
// the static full-shape term (margin, smoothing width, weight), on the upright body's analytic
// clearance (collision/moving_obstacles.h) at each sample's scene time
//   tau_ij = startTimeS + T_0 + ... + T_{i-1} + (j / K) T_i,
// integrated with the objective's trapezoid weights. The piece durations are optimisation
// variables and the obstacles move, so the gradient by T_k has three parts: the sample moves
// along piece i with T_i (position), its weight T_i / K scales with T_i, and its scene time
// grows with every earlier duration and with T_i by j / K (the obstacle clock).
#include <Eigen/Core>

#include "collision/moving_obstacles.h"
#include "plugins/optimizers/minco.h"
#include "plugins/optimizers/penalty_terms.h"

namespace morphplan {

/** Adds the moving-obstacle safety penalty of the whole trajectory (coefficients `coeffs`,
 *  6 rows per piece, and `durations`; K + 1 samples per piece) to the returned cost, its
 *  gradients to `partialCoeffs` and `partialTimes`, and its value to `samples->safety` when
 *  given. Zero when the weight is zero. */
double addMovingSafety(const SamplePenalty& penalty, const MovingObstacleSet& moving, double startTimeS,
                       const MincoCoefficients& coeffs, const Eigen::VectorXd& durations, int K,
                       MincoCoefficients& partialCoeffs, Eigen::VectorXd& partialTimes,
                       PenaltyBreakdown* samples);

}  // namespace morphplan
