#pragma once
// The unconstrained objective the L-BFGS solver sees (paper Eq. 9-13 after the MINCO
// reparameterisation): jerk energy of p and r, time cost w_T T, and the sampled penalties and
// SORR integrated with trapezoid weights; variables are the unconstrained time variables tau
// (one per piece), the interior positions and, when the radius is free, the interior radii.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "collision/moving_obstacles.h"
#include "core/trajectory.h"
#include "plugins/optimizers/minco.h"
#include "plugins/optimizers/penalty_terms.h"

namespace morphplan {

/** Everything fixed during one optimisation. */
struct ObjectiveSettings {
  /** Samples per piece (K; K + 1 points with trapezoid weights). */
  int samplesPerPiece = 16;
  /** w_T in w_T T. */
  double timeWeight = 1.0;
  /** Jerk-energy weight of the position columns and of the radius column. */
  double positionEnergyWeight = 1.0, radiusEnergyWeight = 1.0;
  /** The sample integrand (limits, weights, safety, SORR). */
  SamplePenalty penalty;
  /** Interior waypoints held where they start (pins of a repair, warm_start.h): their gradient
   *  is zero, so L-BFGS never moves them (its directions are built from gradient differences
   *  and steps, both zero in those coordinates). */
  std::vector<int> pinnedWaypoints;
  /** The scene's moving obstacles (null: none), sampled at each sample's scene time
   *  startTimeS + (time along the trajectory) by the same safety penalty (moving_safety.h). */
  const MovingObstacleSet* moving = nullptr;
  /** Scene time of the trajectory's start, s. */
  double startTimeS = 0.0;
};

/** Cost split for reporting. */
struct ObjectiveBreakdown {
  double positionEnergy = 0.0, radiusEnergy = 0.0, timeCost = 0.0;
  PenaltyBreakdown samples;
  double total() const { return positionEnergy + radiusEnergy + timeCost + samples.total(); }
};

/** J(x) with its analytic gradient. */
class MincoObjective {
 public:
  /** @param head, tail boundary states (rows p, v, a; columns x, y, z, r); @param pieces M;
   *  @param headJerk when set, the head jerk is fixed too (Minco4's C^3 first joint; M >= 2). */
  MincoObjective(ObjectiveSettings settings, const Minco4::BoundaryState& head,
                 const Minco4::BoundaryState& tail, int pieces,
                 const std::optional<Eigen::RowVector4d>& headJerk = std::nullopt);

  /** Number of variables: M + 3 (M - 1), plus M - 1 when the radius is free. */
  int dimension() const;
  /** Number of pieces. */
  int pieceCount() const { return pieces_; }
  /** Variables for the given interior waypoints (4 x (M-1)) and durations. */
  Eigen::VectorXd pack(const Eigen::Matrix4Xd& waypoints, const Eigen::VectorXd& durations) const;
  /** Waypoints (radius held at the boundary radius when not free) and durations of x. */
  void unpack(const double* x, Eigen::Matrix4Xd& waypoints, Eigen::VectorXd& durations) const;

  /** J(x); writes dJ/dx into grad (size dimension()) when non-null. */
  double evaluate(const double* x, double* grad, ObjectiveBreakdown* breakdown = nullptr);
  /** The trajectory for x. */
  PiecewiseTrajectory trajectory(const double* x);
  /** Settings in use. */
  const ObjectiveSettings& settings() const { return settings_; }
  /** Field queries of the safety term (centre and body points) saved by exact culling so far
   *  (SafetyCullCache). */
  long culledCentreQueries() const {
    long n = 0;
    for (const SafetyCullCache& c : cull_) n += c.culled;
    return n;
  }
  /** The MINCO instance (parameters of the last evaluation). */
  const Minco4& minco() const { return minco_; }

 private:
  ObjectiveSettings settings_;
  int pieces_;
  bool radiusFree_;
  double heldRadius_;
  Minco4 minco_;
  Eigen::Matrix4Xd waypoints_, gradWaypoints_;
  Eigen::VectorXd durations_, gradTimes_, partialTimes_;
  MincoCoefficients partialCoeffs_;
  /** One SafetyCullCache per sample (piece-major, K + 1 per piece), kept across evaluations. */
  std::vector<SafetyCullCache> cull_;
};

}  // namespace morphplan
