#include "plugins/optimizers/minco_objective.h"

#include "plugins/optimizers/moving_safety.h"
#include "plugins/optimizers/polynomial_extrema.h"
#include "plugins/optimizers/time_map.h"

namespace morphplan {

MincoObjective::MincoObjective(ObjectiveSettings settings, const Minco4::BoundaryState& head,
                               const Minco4::BoundaryState& tail, int pieces,
                               const std::optional<Eigen::RowVector4d>& headJerk)
    : settings_(std::move(settings)),
      pieces_(pieces),
      radiusFree_(settings_.penalty.radiusFree),
      heldRadius_(head(0, 3)) {
  Minco4::BoundaryState h = head, t = tail;
  if (!radiusFree_) {
    // A held radius is exactly constant: boundary radius everywhere, no radius rates.
    h.col(3) << heldRadius_, 0.0, 0.0;
    t.col(3) << heldRadius_, 0.0, 0.0;
  }
  if (headJerk) {
    Eigen::RowVector4d j = *headJerk;
    if (!radiusFree_) j(3) = 0.0;
    minco_.setConditions(h, j, t, pieces_);
  } else {
    minco_.setConditions(h, t, pieces_);
  }
  waypoints_.setZero(4, pieces_ - 1);
  durations_.setOnes(pieces_);
  cull_.assign(static_cast<std::size_t>(pieces_) * (settings_.samplesPerPiece + 1), SafetyCullCache{});
}

int MincoObjective::dimension() const {
  return pieces_ + (radiusFree_ ? 4 : 3) * (pieces_ - 1);
}

Eigen::VectorXd MincoObjective::pack(const Eigen::Matrix4Xd& waypoints,
                                     const Eigen::VectorXd& durations) const {
  Eigen::VectorXd x(dimension());
  for (int i = 0; i < pieces_; ++i) x(i) = tauFromDuration(durations(i));
  const int n = pieces_ - 1;
  for (int i = 0; i < n; ++i) x.segment<3>(pieces_ + 3 * i) = waypoints.col(i).head<3>();
  if (radiusFree_)
    for (int i = 0; i < n; ++i) x(pieces_ + 3 * n + i) = waypoints(3, i);
  return x;
}

void MincoObjective::unpack(const double* x, Eigen::Matrix4Xd& waypoints, Eigen::VectorXd& durations) const {
  const int n = pieces_ - 1;
  durations.resize(pieces_);
  for (int i = 0; i < pieces_; ++i) durations(i) = durationFromTau(x[i]);
  waypoints.resize(4, n);
  for (int i = 0; i < n; ++i) {
    waypoints.col(i).head<3>() = Eigen::Map<const Eigen::Vector3d>(x + pieces_ + 3 * i);
    waypoints(3, i) = radiusFree_ ? x[pieces_ + 3 * n + i] : heldRadius_;
  }
}

namespace {

// SORR a int ((r - r_ref) / r_ref)^2 dt, exact per piece (r is a quintic); adds its gradients
// to the coefficient and time partials and returns it.
double exactSorr(const MincoCoefficients& coeffs, const Eigen::VectorXd& durations, double a, double ref,
                 MincoCoefficients& partialCoeffs, Eigen::VectorXd& partialTimes) {
  double sorrCost = 0.0;
  for (int i = 0; i < durations.size(); ++i) {
    const double T = durations(i);
    double d[6], tp[12];
    for (int k = 0; k < 6; ++k) d[k] = coeffs(6 * i + k, 3) / ref;
    d[0] -= 1.0;
    tp[0] = 1.0;
    for (int k = 1; k < 12; ++k) tp[k] = tp[k - 1] * T;
    double value = 0.0, atT = 0.0;
    for (int j = 0; j < 6; ++j) {
      double row = 0.0;
      for (int k = 0; k < 6; ++k) row += d[k] * tp[j + k + 1] / (j + k + 1);
      value += d[j] * row;
      partialCoeffs(6 * i + j, 3) += 2.0 * a * row / ref;
      atT += d[j] * tp[j];
    }
    sorrCost += a * value;
    partialTimes(i) += a * atT * atT;
  }
  return sorrCost;
}

// The sampled penalties of one piece (coefficients c, duration T; K + 1 samples with trapezoid
// weights) added to `cost` (and to `samples` when given); their gradients by the piece's
// coefficients and duration added to gc and gT.
void samplePiece(const SamplePenalty& penalty, const Eigen::Matrix<double, 6, 4>& c, double T, int K,
                 PenaltyBreakdown* samples, SafetyCullCache* cull, double& cost,
                 Eigen::Matrix<double, 6, 4>& gc, double& gT) {
  FlatState s, g;
  // Coefficients of sigma and of its first three derivatives (rows: powers of t), so that
  // each sample is a few short Horner chains per column; the basis vectors are only formed
  // for samples whose penalty is active.
  Eigen::Matrix<double, 5, 4> cv;
  Eigen::Matrix<double, 4, 4> ca;
  Eigen::Matrix<double, 3, 4> cj;
  for (int k = 0; k < 5; ++k) cv.row(k) = (k + 1.0) * c.row(k + 1);
  for (int k = 0; k < 4; ++k) ca.row(k) = (k + 1.0) * cv.row(k + 1);
  for (int k = 0; k < 3; ++k) cj.row(k) = (k + 1.0) * ca.row(k + 1);
  const double h = T / K;
  for (int j = 0; j <= K; ++j) {
    const double t = j * h;
    s.pos = c.row(5).transpose();
    for (int k = 4; k >= 0; --k) s.pos = s.pos * t + c.row(k).transpose();
    s.vel = cv.row(4).transpose();
    for (int k = 3; k >= 0; --k) s.vel = s.vel * t + cv.row(k).transpose();
    s.acc = ca.row(3).transpose();
    for (int k = 2; k >= 0; --k) s.acc = s.acc * t + ca.row(k).transpose();
    g.pos.setZero();
    g.vel.setZero();
    g.acc.setZero();
    PenaltyBreakdown local;
    bool active = false;
    const double value = penalty.evaluate(s, g, samples ? &local : nullptr, &active, cull + j);
    const double trap = (j == 0 || j == K) ? 0.5 : 1.0;
    const double omega = trap * h;
    if (samples) {
      samples->dynamics += omega * local.dynamics;
      samples->radius += omega * local.radius;
      samples->sorr += omega * local.sorr;
      samples->safety += omega * local.safety;
      samples->bounds += omega * local.bounds;
      samples->bodyQueries += local.bodyQueries;
    }
    if (!active) continue;
    cost += omega * value;
    const double t2 = t * t, t3 = t2 * t, t4 = t2 * t2, t5 = t4 * t;
    Eigen::Matrix<double, 6, 1> b0, b1, b2;
    b0 << 1.0, t, t2, t3, t4, t5;
    b1 << 0.0, 1.0, 2.0 * t, 3.0 * t2, 4.0 * t3, 5.0 * t4;
    b2 << 0.0, 0.0, 2.0, 6.0 * t, 12.0 * t2, 20.0 * t3;
    gc.noalias() += omega * (b0 * g.pos.transpose() + b1 * g.vel.transpose() + b2 * g.acc.transpose());
    const Eigen::Vector4d jerk = (cj.row(0) + t * cj.row(1) + t2 * cj.row(2)).transpose();
    // The sample sits at t = (j / K) T: it moves with T, and so does its weight.
    gT +=
        trap / K * value + omega * (double(j) / K) * (g.pos.dot(s.vel) + g.vel.dot(s.acc) + g.acc.dot(jerk));
  }
}

// Whether the quintic r (coefficients r[0..5], local time) stays inside [lo, hi] on [0, T], by
// its Bernstein coefficients on [0, T] (their hull contains the curve): then the range term is
// zero at every extremum and the root search can be skipped (exact culling). The guard covers
// the rounding of the basis change.
bool radiusInsideRange(const double* r, double T, double lo, double hi) {
  constexpr double kGuard = 1e-12;
  // a_k = r_k T^k; b_i = sum_{k <= i} C(i, k) / C(5, k) a_k.
  double a[6];
  double tk = 1.0;
  for (int k = 0; k < 6; ++k, tk *= T) a[k] = r[k] * tk;
  const double b[6] = {
      a[0],
      a[0] + a[1] / 5.0,
      a[0] + 2.0 * a[1] / 5.0 + a[2] / 10.0,
      a[0] + 3.0 * a[1] / 5.0 + 3.0 * a[2] / 10.0 + a[3] / 10.0,
      a[0] + 4.0 * a[1] / 5.0 + 6.0 * a[2] / 10.0 + 4.0 * a[3] / 10.0 + a[4] / 5.0,
      a[0] + a[1] + a[2] + a[3] + a[4] + a[5],
  };
  for (double v : b)
    if (!(v > lo + kGuard && v < hi - kGuard)) return false;
  return true;
}

// The radius-range term once more at each interior extremum of the piece's radius (the roots of
// r', polynomial_extrema.h), weighted like one sample (T / K): samples alone let the quintic
// bulge past a bound between them. By the envelope theorem dr(t*)/dc = basis(t*) (r'(t*) = 0),
// and t* is in local time, so T enters only through the weight.
void radiusExtremaPiece(const SamplePenalty& penalty, const Eigen::Matrix<double, 6, 4>& c, double T, int K,
                        PenaltyBreakdown* samples, double& cost, Eigen::Matrix<double, 6, 4>& gc,
                        double& gT) {
  if (!penalty.radiusFree) return;
  double r[6], dr[5], roots[4];
  for (int k = 0; k < 6; ++k) r[k] = c(k, 3);
  if (radiusInsideRange(r, T, penalty.rMin, penalty.rMax)) return;
  for (int k = 0; k < 5; ++k) dr[k] = (k + 1) * r[k + 1];
  // The ends are samples already; a rest boundary (r' = 0 there) is a root of r' that bisection
  // puts a rounding error inside or outside: excluding a margin keeps the cost continuous.
  const double edge = 1e-6 * T;
  const int count = realRootsSmall(dr, 4, 0.0, T, roots);
  for (int j = 0; j < count; ++j) {
    const double t = roots[j];
    if (t <= edge || t >= T - edge) continue;
    double slope = 0.0;
    double rt = r[5];
    for (int k = 4; k >= 0; --k) rt = rt * t + r[k];
    const double value = penalty.radiusRangeTerm(rt, slope);
    if (value == 0.0 && slope == 0.0) continue;
    const double omega = T / K;
    cost += omega * value;
    if (samples) samples->radius += omega * value;
    double tk = 1.0;
    for (int k = 0; k < 6; ++k, tk *= t) gc(k, 3) += omega * slope * tk;
    gT += value / K;
  }
}

}  // namespace

double MincoObjective::evaluate(const double* x, double* grad, ObjectiveBreakdown* breakdown) {
  unpack(x, waypoints_, durations_);
  minco_.setParameters(waypoints_, durations_);

  const Eigen::Vector4d energyWeights(settings_.positionEnergyWeight, settings_.positionEnergyWeight,
                                      settings_.positionEnergyWeight, settings_.radiusEnergyWeight);
  partialCoeffs_.setZero(6 * pieces_, 4);
  partialTimes_.setZero(pieces_);
  const Eigen::Vector4d energyColumns =
      minco_.addEnergyWithGradients(energyWeights, partialCoeffs_, partialTimes_);
  double cost = energyWeights.dot(energyColumns);

  const double wT = settings_.timeWeight;
  cost += wT * durations_.sum();
  partialTimes_.array() += wT;

  double sorrCost = 0.0;
  const double a = settings_.penalty.sampledSorr ? 0.0 : settings_.penalty.weights.sorr;
  if (a > 0.0) {
    sorrCost = exactSorr(minco_.coefficients(), durations_, a, settings_.penalty.sorrReference,
                         partialCoeffs_, partialTimes_);
    cost += sorrCost;
  }

  const int K = settings_.samplesPerPiece;
  const MincoCoefficients& coeffs = minco_.coefficients();
  PenaltyBreakdown* samples = breakdown ? &breakdown->samples : nullptr;
  for (int i = 0; i < pieces_; ++i) {
    Eigen::Matrix<double, 6, 4> gc = Eigen::Matrix<double, 6, 4>::Zero();
    double gT = 0.0;
    samplePiece(settings_.penalty, coeffs.middleRows<6>(6 * i), durations_(i), K, samples,
                cull_.data() + static_cast<std::size_t>(i) * (K + 1), cost, gc, gT);
    radiusExtremaPiece(settings_.penalty, coeffs.middleRows<6>(6 * i), durations_(i), K, samples, cost, gc,
                       gT);
    partialCoeffs_.middleRows<6>(6 * i) += gc;
    partialTimes_(i) += gT;
  }
  if (settings_.moving)
    cost += addMovingSafety(settings_.penalty, *settings_.moving, settings_.startTimeS, coeffs, durations_, K,
                            partialCoeffs_, partialTimes_, samples);
  if (breakdown) {
    breakdown->positionEnergy = settings_.positionEnergyWeight * energyColumns.head<3>().sum();
    breakdown->radiusEnergy = settings_.radiusEnergyWeight * energyColumns(3);
    breakdown->timeCost = wT * durations_.sum();
    breakdown->samples.sorr += sorrCost;
  }
  if (!grad) return cost;

  minco_.propagateGradient(partialCoeffs_, partialTimes_, gradWaypoints_, gradTimes_);
  const int n = pieces_ - 1;
  for (int i = 0; i < pieces_; ++i) grad[i] = gradTimes_(i) * durationGradient(x[i]);
  for (int i = 0; i < n; ++i)
    Eigen::Map<Eigen::Vector3d>(grad + pieces_ + 3 * i) = gradWaypoints_.col(i).head<3>();
  if (radiusFree_)
    for (int i = 0; i < n; ++i) grad[pieces_ + 3 * n + i] = gradWaypoints_(3, i);
  for (int i : settings_.pinnedWaypoints) {
    if (i < 0 || i >= n) continue;
    Eigen::Map<Eigen::Vector3d>(grad + pieces_ + 3 * i).setZero();
    if (radiusFree_) grad[pieces_ + 3 * n + i] = 0.0;
  }
  return cost;
}

PiecewiseTrajectory MincoObjective::trajectory(const double* x) {
  unpack(x, waypoints_, durations_);
  minco_.setParameters(waypoints_, durations_);
  std::vector<TrajectoryPiece> pieces(static_cast<std::size_t>(pieces_));
  for (int i = 0; i < pieces_; ++i) {
    pieces[i].duration = durations_(i);
    pieces[i].coefficients = minco_.coefficients().middleRows<6>(6 * i);
  }
  return PiecewiseTrajectory(std::move(pieces));
}

}  // namespace morphplan
