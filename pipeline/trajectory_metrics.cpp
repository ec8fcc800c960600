#include "pipeline/trajectory_metrics.h"

#include <cmath>
#include <limits>

#include "core/flatness.h"

namespace morphplan {

double PowerModel::thrustCoefficient() const {
  const double discArea = 4.0 * M_PI * rotorRadius * rotorRadius;
  return 1.0 / (std::sqrt(2.0 * airDensity * discArea) * figureOfMerit * drivetrainEfficiency);
}

double PowerModel::overlapCoefficient(double hoverMass, double rMin, double rMax) const {
  const double hover = thrustCoefficient() * std::pow(hoverMass * kGravity, 1.5);
  const double dev = (rMin - rMax) / rMax;
  return overlapLossFraction * hover / (dev * dev);
}

std::map<std::string, double> computeTrajectoryMetrics(const PlanningProblem& problem,
                                                       const PiecewiseTrajectory& trajectory,
                                                       const MetricOptions& options) {
  std::map<std::string, double> m;
  // Jerk energies are exact: the integral of a squared quadratic per piece.
  double pce = 0.0, rce = 0.0;
  for (const auto& piece : trajectory.pieces()) {
    const double T = piece.duration, T2 = T * T, T3 = T2 * T, T4 = T2 * T2, T5 = T4 * T;
    for (int col = 0; col < 4; ++col) {
      const double c3 = piece.coefficients(3, col), c4 = piece.coefficients(4, col),
                   c5 = piece.coefficients(5, col);
      const double e = 36 * c3 * c3 * T + 144 * c3 * c4 * T2 + 240 * c3 * c5 * T3 + 192 * c4 * c4 * T3 +
                       720 * c4 * c5 * T4 + 720 * c5 * c5 * T5;
      (col < 3 ? pce : rce) += e;
    }
  }
  const double rMaxRobot = problem.robot ? problem.robot->maxRadius() : 0.211;
  const double rMinRobot = problem.robot ? problem.robot->minRadius() : 0.131;
  const Payload* payload = problem.payload ? &*problem.payload : nullptr;
  const double massAtMax = problem.robot ? problem.robot->massProperties(rMaxRobot, payload).mass : 1.665;
  const double cF = options.power.thrustCoefficient();
  const double cR = options.power.overlapCoefficient(massAtMax, rMinRobot, rMaxRobot);

  const double T = trajectory.duration();
  const int n = std::max(2, static_cast<int>(std::ceil(T / options.step)));
  const double h = T / n;
  double sorr = 0.0, energy = 0.0, maxSpeed = 0.0, maxAcc = 0.0;
  const Eigen::Vector3d g(0.0, 0.0, kGravity);
  for (int k = 0; k <= n; ++k) {
    const double t = k * h, w = (k == 0 || k == n) ? 0.5 * h : h;
    const Eigen::Vector4d s = trajectory.evaluate(t), v = trajectory.evaluate(t, 1),
                          a = trajectory.evaluate(t, 2);
    const double dev = (s(3) - rMaxRobot) / rMaxRobot;
    sorr += w * options.sorrWeight * dev * dev;
    // The mass does not depend on the radius (the same links move), so m is evaluated once.
    const double F = massAtMax * (a.head<3>() + g).norm();
    energy += w * (cF * std::pow(F, 1.5) + cR * dev * dev);
    maxSpeed = std::max(maxSpeed, v.head<3>().norm());
    maxAcc = std::max(maxAcc, a.head<3>().norm());
  }
  double minClearance = std::numeric_limits<double>::infinity();
  if (problem.collision.clearance) {
    const int nc = std::max(2, static_cast<int>(std::ceil(T / options.clearanceStep)));
    for (int k = 0; k <= nc; ++k) {
      const double t = T * k / nc;
      const Eigen::Vector4d s = trajectory.evaluate(t), a = trajectory.evaluate(t, 2);
      const Eigen::Matrix3d R = attitudeFromAcceleration(a.head<3>(), options.yaw);
      minClearance =
          std::min(minClearance, problem.collision.clearance->evaluate(s.head<3>(), s(3), R).clearance);
    }
  }
  m["pce"] = pce;
  m["rce"] = rce;
  m["sorr"] = sorr;
  m["time_cost"] = options.timeWeight * T;
  m["total_cost"] = pce + rce + sorr + options.timeWeight * T;
  m["energy_kj"] = energy / 1000.0;
  m["duration_s"] = T;
  m["min_clearance_m"] = std::isfinite(minClearance) ? minClearance : 0.0;
  m["max_speed"] = maxSpeed;
  m["max_acc"] = maxAcc;
  return m;
}

}  // namespace morphplan
