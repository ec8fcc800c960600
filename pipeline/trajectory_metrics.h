#pragma once
// Table I metrics of a trajectory (paper Sec. V-A) under the plan JSON's metric names:
// pce = int ||p'''||^2 dt, rce = int (r''')^2 dt, sorr = int a ((r - r_max)/r_max)^2 dt,
// time_cost = w_T T, total_cost = their sum, energy_kj from the power model below, and
// duration_s, min_clearance_m, max_speed, max_acc.
#include <map>
#include <string>

#include "core/trajectory.h"
#include "plugins/api/planning_problem.h"

namespace morphplan {

/** Power model P = c_F ||F||^{3/2} + c_r ((r - r_max)/r_max)^2, F = m ||a + g||.
 *  c_F from momentum theory: ideal induced power of thrust F over the total disc area A of the
 *  four rotors is F^{3/2} / sqrt(2 rho A); divided by the figure of merit and the motor/ESC
 *  efficiency. c_r is the blade-overlap loss: at r_min it costs `overlapLossFraction` of the
 *  hover power at r_max (the paper's cited finding: smaller sizes overlap and lose thrust). */
struct PowerModel {
  /** Rotor radius, m (5-inch propellers). */
  double rotorRadius = 0.0635;
  /** Air density, kg/m^3. */
  double airDensity = 1.225;
  /** Rotor figure of merit and motor/ESC efficiency. */
  double figureOfMerit = 0.6, drivetrainEfficiency = 0.75;
  /** Extra power at r_min as a fraction of hover power at r_max. */
  double overlapLossFraction = 0.10;
  /** c_F, W / N^{3/2}. */
  double thrustCoefficient() const;
  /** c_r, W, for a robot of hover mass m and radius range [rMin, rMax]. */
  double overlapCoefficient(double hoverMass, double rMin, double rMax) const;
};

/** Weights and resolution of the metrics. */
struct MetricOptions {
  /** a of SORR and w_T of the time cost (must match the optimizer's for comparable totals). */
  double sorrWeight = 3.0;
  double timeWeight = 1.0;
  /** Integration / sampling step, s. */
  double step = 0.002;
  /** Clearance sampling step, s. */
  double clearanceStep = 0.01;
  double yaw = 0.0;
  PowerModel power;
};

/** Computes the metrics (no wall times: the pipeline adds frontend_time_s, optimizer_time_s,
 *  verify_time_s). min_clearance_m is the full-shape clearance on the distance field (minimum
 *  over the body and payload sample points), not the FCL distance. */
std::map<std::string, double> computeTrajectoryMetrics(const PlanningProblem& problem,
                                                       const PiecewiseTrajectory& trajectory,
                                                       const MetricOptions& options = {});

}  // namespace morphplan
