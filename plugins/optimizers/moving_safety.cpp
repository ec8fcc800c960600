#include "plugins/optimizers/moving_safety.h"

namespace morphplan {

double addMovingSafety(const SamplePenalty& penalty, const MovingObstacleSet& moving, double startTimeS,
                       const MincoCoefficients& coeffs, const Eigen::VectorXd& durations, int K,
                       MincoCoefficients& partialCoeffs, Eigen::VectorXd& partialTimes,
                       PenaltyBreakdown* samples) {
  const double w = penalty.weights.safety;
  if (!(w > 0.0) || moving.empty()) return 0.0;
  const int pieces = static_cast<int>(durations.size());
  // d cost / d (scene time) summed per piece: every later piece's samples move with T_i too.
  Eigen::VectorXd clockGrad = Eigen::VectorXd::Zero(pieces);
  double cost = 0.0, pieceStart = startTimeS;
  for (int i = 0; i < pieces; ++i) {
    const double T = durations(i), h = T / K;
    const Eigen::Matrix<double, 6, 4> c = coeffs.middleRows<6>(6 * i);
    for (int j = 0; j <= K; ++j) {
      const double t = j * h;
      Eigen::Matrix<double, 6, 1> b0, b1;
      double tk = 1.0;
      for (int k = 0; k < 6; ++k, tk *= t) b0(k) = tk;
      b1 << 0.0, 1.0, 2.0 * t, 3.0 * t * t, 4.0 * t * t * t, 5.0 * t * t * t * t;
      const Eigen::Vector4d pos = c.transpose() * b0;
      Eigen::Vector3d gP;
      double gR = 0.0, gT = 0.0;
      const double clr = moving.clearance(pos.head<3>(), pos[3], pieceStart + t, &gP, &gR, &gT);
      double value = 0.0, slope = 0.0;
      penaltyFunction(penalty.kind, penalty.epsilonSafety, penalty.margin - clr, value, slope);
      if (value == 0.0 && slope == 0.0) continue;
      const double trap = (j == 0 || j == K) ? 0.5 : 1.0, omega = trap * h;
      value *= w;
      slope *= w;
      cost += omega * value;
      if (samples) samples->safety += omega * value;
      // d value / d (p, r, clock) = -slope d clearance / d (p, r, clock).
      Eigen::Vector4d gState;
      gState << -slope * gP, -slope * gR;
      partialCoeffs.middleRows<6>(6 * i).noalias() += omega * b0 * gState.transpose();
      const Eigen::Vector4d vel = c.transpose() * b1;
      const double gClock = -slope * gT, frac = static_cast<double>(j) / K;
      partialTimes(i) += trap / K * value + omega * frac * (gState.dot(vel) + gClock);
      clockGrad(i) += omega * gClock;
    }
    pieceStart += T;
  }
  // Piece i's scene times include every earlier duration.
  double later = 0.0;
  for (int i = pieces - 1; i >= 0; --i) {
    partialTimes(i) += later;
    later += clockGrad(i);
  }
  return cost;
}

}  // namespace morphplan
