#include "plugins/optimizers/minco.h"

#include <algorithm>
#include <cassert>
#include <stdexcept>

namespace morphplan {
namespace {

// a . b summed as (a0 b0 + a1 b1) + (a2 b2 + a3 b3): the order Eigen used for the strided rows of
// the former column-major storage; a packet dot of contiguous rows rounds differently, and the
// plans' retry decisions follow a rounding change chaotically (same bits as before).
template <typename A, typename B>
double dotInPairs(const A& a, const B& b) {
  return (a(0) * b(0) + a(1) * b(1)) + (a(2) * b(2) + a(3) * b(3));
}

/** The MINCO system's band (upper and lower): six coefficients per piece. */
constexpr int kMincoBand = 6;

}  // namespace

void BandedSystem::create(int n, int lower, int upper) {
  n_ = n;
  lower_ = lower;
  upper_ = upper;
  width_ = lower + upper + 1;
  data_.assign(static_cast<std::size_t>(width_ * n), 0.0);
  first_.clear();
  last_.clear();
}

void BandedSystem::reset() {
  std::fill(data_.begin(), data_.end(), 0.0);
}

void BandedSystem::analyze() {
  // Symbolic elimination on the envelope: row i's entries after the factorisation lie in
  // columns first_[i] .. last_[i] (every fill-in stays inside, as in any profile LU).
  first_.assign(static_cast<std::size_t>(n_), 0);
  last_.assign(static_cast<std::size_t>(n_), 0);
  for (int i = 0; i < n_; ++i) {
    int lo = i, hi = i;
    for (int j = std::max(0, i - lower_); j <= std::min(n_ - 1, i + upper_); ++j)
      if ((*this)(i, j) != 0.0) {
        lo = std::min(lo, j);
        hi = std::max(hi, j);
      }
    first_[i] = lo;
    last_[i] = hi;
  }
  for (int k = 0; k < n_; ++k)
    for (int i = k + 1; i <= std::min(k + lower_, n_ - 1); ++i)
      if (first_[i] <= k) last_[i] = std::max(last_[i], last_[k]);
}

void BandedSystem::factorize() {
  factorizeAndForward(nullptr);
}

void BandedSystem::factorizeAndForward(MincoCoefficients* b) {
  if (first_.empty()) analyze();
  // The same operations per entry in the same order as the dense-band elimination (each entry
  // gets its updates for k ascending); the envelope only skips updates by exact zeros, so the
  // bits are those of the full-band loop. Divisions, not multiplications by a reciprocal: a
  // reciprocal pivot moves rounding, and the plans' retry decisions follow it chaotically.
  for (int k = 0; k < n_; ++k) {
    const int iEnd = std::min(k + lower_, n_ - 1);
    const int len = last_[k] - k;
    const double pivot = (*this)(k, k);
    const double* rowK = &data_[static_cast<std::size_t>(index(k, k))];
    for (int i = k + 1; i <= iEnd; ++i) {
      if (first_[i] > k) continue;
      double& lik = (*this)(i, k);
      if (lik == 0.0) continue;
      lik /= pivot;
      double* rowI = &data_[static_cast<std::size_t>(index(i, k))];
      if (upper_ == kMincoBand) {
        // Fixed length (the band's): unrolled into packed operations. Past the envelope rowK
        // holds zeros, so the extra updates leave every entry's value as it was.
        for (int j = 1; j <= kMincoBand; ++j) rowI[j] -= lik * rowK[j];
      } else {
        for (int j = 1; j <= len; ++j) rowI[j] -= lik * rowK[j];
      }
      // Forward substitution of the right-hand side fused in: row k of b is final here.
      if (b != nullptr) b->row(i) -= lik * b->row(k);
    }
  }
}

void BandedSystem::solve(MincoCoefficients& b) const {
  for (int j = 0; j < n_; ++j) {
    const int iEnd = std::min(j + lower_, n_ - 1);
    for (int i = j + 1; i <= iEnd; ++i) {
      if (first_[i] > j) continue;
      const double l = (*this)(i, j);
      if (l != 0.0) b.row(i) -= l * b.row(j);
    }
  }
  backSubstitute(b);
}

void BandedSystem::backSubstitute(MincoCoefficients& b) const {
  // Row by row with the sum kept in registers; entry i still receives its updates for j
  // descending, as in the column-by-column loop, so the bits are the same.
  for (int i = n_ - 1; i >= 0; --i) {
    const double* rowU = &data_[static_cast<std::size_t>(index(i, i))];
    Eigen::RowVector4d x = b.row(i);
    for (int j = last_[i]; j > i; --j) {
      const double u = rowU[j - i];
      if (u != 0.0) x -= u * b.row(j);
    }
    b.row(i) = x / rowU[0];
  }
}

void BandedSystem::solveAdjoint(MincoCoefficients& b) const {
  // A^T = U^T L^T: forward with U^T, then backward with L^T (unit diagonal). Row by row as in
  // backSubstitute; each entry's updates come in the order of the column-by-column loops.
  for (int i = 0; i < n_; ++i) {
    Eigen::RowVector4d x = b.row(i);
    for (int j = std::max(0, i - upper_); j < i; ++j) {
      if (last_[j] < i) continue;
      const double u = (*this)(j, i);
      if (u != 0.0) x -= u * b.row(j);
    }
    b.row(i) = x / (*this)(i, i);
  }
  for (int i = n_ - 1; i >= 0; --i) {
    Eigen::RowVector4d x = b.row(i);
    for (int j = std::min(i + lower_, n_ - 1); j > i; --j) {
      if (first_[j] > i) continue;
      const double l = (*this)(j, i);
      if (l != 0.0) x -= l * b.row(j);
    }
    b.row(i) = x;
  }
}

void Minco4::setConditions(const BoundaryState& head, const BoundaryState& tail, int pieces) {
  assert(pieces >= 1);
  pieces_ = pieces;
  head_ = head;
  tail_ = tail;
  system_.create(6 * pieces, kMincoBand, kMincoBand);
  coeffs_.setZero(6 * pieces, 4);
  adjoint_.setZero(6 * pieces, 4);
  durations_.setOnes(pieces);
  headJerkFixed_ = false;
  headJerk_.setZero();
  analyzeSystem();
}

void Minco4::analyzeSystem() {
  // Unit durations make every entry of the pattern non-zero, so the envelope is the
  // structure's (no numeric cancellation can hide an entry).
  durations_.setOnes(pieces_);
  system_.reset();
  fillSystem();
  system_.analyze();
}

void Minco4::setConditions(const BoundaryState& head, const Eigen::RowVector4d& headJerk,
                           const BoundaryState& tail, int pieces) {
  if (pieces < 2) throw std::invalid_argument("Minco4: a fixed head jerk needs at least two pieces");
  setConditions(head, tail, pieces);
  headJerkFixed_ = true;
  headJerk_ = headJerk;
  analyzeSystem();
}

void Minco4::fillJerkSnapRows(int i, double t1, double t2) {
  BandedSystem& A = system_;
  const int b = 6 * i;
  if (i == 0 && headJerkFixed_) {
    // Head jerk (pivot 6), then the first joint's jerk continuity (pivot 24 T_0); no snap
    // continuity at this joint. The first block's pivots are then 6, 24 T_0, -1.5 T_0^5, -1, -1,
    // -2 (by hand; test_minco.cpp checks the solve against a dense one).
    A(3, 3) = 6.0;
    A(4, 3) = 6.0;
    A(4, 4) = 24.0 * t1;
    A(4, 5) = 60.0 * t2;
    A(4, 9) = -6.0;
    return;
  }
  // Jerk and snap continuity first, so the pivots (6, 24) never vanish.
  A(b + 3, b + 3) = 6.0;
  A(b + 3, b + 4) = 24.0 * t1;
  A(b + 3, b + 5) = 60.0 * t2;
  A(b + 3, b + 9) = -6.0;
  A(b + 4, b + 4) = 24.0;
  A(b + 4, b + 5) = 120.0 * t1;
  A(b + 4, b + 10) = -24.0;
}

void Minco4::setParameters(const Eigen::Matrix4Xd& waypoints, const Eigen::VectorXd& durations) {
  assert(waypoints.cols() == pieces_ - 1 && durations.size() == pieces_);
  durations_ = durations;
  system_.reset();
  fillSystem();
  // The right-hand side is solved in place in coeffs_.
  coeffs_.setZero();
  coeffs_.topRows<3>() = head_;
  if (headJerkFixed_) coeffs_.row(3) = headJerk_;
  for (int i = 0; i < pieces_ - 1; ++i) coeffs_.row(6 * i + 5) = waypoints.col(i).transpose();
  coeffs_.bottomRows<3>() = tail_;
  system_.factorizeAndForward(&coeffs_);
  system_.backSubstitute(coeffs_);
}

void Minco4::fillSystem() {
  BandedSystem& A = system_;
  A(0, 0) = 1.0;
  A(1, 1) = 1.0;
  A(2, 2) = 2.0;
  for (int i = 0; i < pieces_ - 1; ++i) {
    const double t1 = durations_(i), t2 = t1 * t1, t3 = t2 * t1, t4 = t2 * t2, t5 = t4 * t1;
    const int b = 6 * i;
    fillJerkSnapRows(i, t1, t2);
    // Waypoint: the end of piece i passes through q_i.
    A(b + 5, b + 0) = 1.0;
    A(b + 5, b + 1) = t1;
    A(b + 5, b + 2) = t2;
    A(b + 5, b + 3) = t3;
    A(b + 5, b + 4) = t4;
    A(b + 5, b + 5) = t5;
    // Position, velocity, acceleration continuity.
    A(b + 6, b + 0) = 1.0;
    A(b + 6, b + 1) = t1;
    A(b + 6, b + 2) = t2;
    A(b + 6, b + 3) = t3;
    A(b + 6, b + 4) = t4;
    A(b + 6, b + 5) = t5;
    A(b + 6, b + 6) = -1.0;
    A(b + 7, b + 1) = 1.0;
    A(b + 7, b + 2) = 2.0 * t1;
    A(b + 7, b + 3) = 3.0 * t2;
    A(b + 7, b + 4) = 4.0 * t3;
    A(b + 7, b + 5) = 5.0 * t4;
    A(b + 7, b + 7) = -1.0;
    A(b + 8, b + 2) = 2.0;
    A(b + 8, b + 3) = 6.0 * t1;
    A(b + 8, b + 4) = 12.0 * t2;
    A(b + 8, b + 5) = 20.0 * t3;
    A(b + 8, b + 8) = -2.0;
  }
  const int last = pieces_ - 1, b = 6 * last;
  const double t1 = durations_(last), t2 = t1 * t1, t3 = t2 * t1, t4 = t2 * t2, t5 = t4 * t1;
  A(b + 3, b + 0) = 1.0;
  A(b + 3, b + 1) = t1;
  A(b + 3, b + 2) = t2;
  A(b + 3, b + 3) = t3;
  A(b + 3, b + 4) = t4;
  A(b + 3, b + 5) = t5;
  A(b + 4, b + 1) = 1.0;
  A(b + 4, b + 2) = 2.0 * t1;
  A(b + 4, b + 3) = 3.0 * t2;
  A(b + 4, b + 4) = 4.0 * t3;
  A(b + 4, b + 5) = 5.0 * t4;
  A(b + 5, b + 2) = 2.0;
  A(b + 5, b + 3) = 6.0 * t1;
  A(b + 5, b + 4) = 12.0 * t2;
  A(b + 5, b + 5) = 20.0 * t3;
}

Eigen::Vector4d Minco4::energyPerColumn() const {
  Eigen::Vector4d e = Eigen::Vector4d::Zero();
  for (int i = 0; i < pieces_; ++i) {
    const double t1 = durations_(i), t2 = t1 * t1, t3 = t2 * t1, t4 = t2 * t2, t5 = t4 * t1;
    const Eigen::Array4d c3 = coeffs_.row(6 * i + 3).transpose().array();
    const Eigen::Array4d c4 = coeffs_.row(6 * i + 4).transpose().array();
    const Eigen::Array4d c5 = coeffs_.row(6 * i + 5).transpose().array();
    e += (36.0 * c3 * c3 * t1 + 144.0 * c3 * c4 * t2 + 240.0 * c3 * c5 * t3 + 192.0 * c4 * c4 * t3 +
          720.0 * c4 * c5 * t4 + 720.0 * c5 * c5 * t5)
             .matrix();
  }
  return e;
}

double Minco4::energy(const Eigen::Vector4d& columnWeights) const {
  return columnWeights.dot(energyPerColumn());
}

void Minco4::addEnergyGradByCoeffs(const Eigen::Vector4d& w, MincoCoefficients& grad) const {
  const Eigen::Array4d wa = w.array();
  for (int i = 0; i < pieces_; ++i) {
    const double t1 = durations_(i), t2 = t1 * t1, t3 = t2 * t1, t4 = t2 * t2, t5 = t4 * t1;
    const Eigen::Array4d c3 = coeffs_.row(6 * i + 3).transpose().array();
    const Eigen::Array4d c4 = coeffs_.row(6 * i + 4).transpose().array();
    const Eigen::Array4d c5 = coeffs_.row(6 * i + 5).transpose().array();
    grad.row(6 * i + 3) += (wa * (72.0 * c3 * t1 + 144.0 * c4 * t2 + 240.0 * c5 * t3)).matrix().transpose();
    grad.row(6 * i + 4) += (wa * (144.0 * c3 * t2 + 384.0 * c4 * t3 + 720.0 * c5 * t4)).matrix().transpose();
    grad.row(6 * i + 5) += (wa * (240.0 * c3 * t3 + 720.0 * c4 * t4 + 1440.0 * c5 * t5)).matrix().transpose();
  }
}

void Minco4::addEnergyGradByTimes(const Eigen::Vector4d& w, Eigen::VectorXd& grad) const {
  for (int i = 0; i < pieces_; ++i) {
    const double t1 = durations_(i), t2 = t1 * t1;
    // d/dT of int_0^T ||j||^2 is the jerk energy density at T.
    const Eigen::Array4d jerk = 6.0 * coeffs_.row(6 * i + 3).transpose().array() +
                                24.0 * t1 * coeffs_.row(6 * i + 4).transpose().array() +
                                60.0 * t2 * coeffs_.row(6 * i + 5).transpose().array();
    grad(i) += (w.array() * jerk * jerk).sum();
  }
}

Eigen::Vector4d Minco4::addEnergyWithGradients(const Eigen::Vector4d& w, MincoCoefficients& gradC,
                                               Eigen::VectorXd& gradT) const {
  const Eigen::Array4d wa = w.array();
  Eigen::Array4d e = Eigen::Array4d::Zero();
  for (int i = 0; i < pieces_; ++i) {
    const double t1 = durations_(i), t2 = t1 * t1, t3 = t2 * t1, t4 = t2 * t2, t5 = t4 * t1;
    const Eigen::Array4d c3 = coeffs_.row(6 * i + 3).transpose().array();
    const Eigen::Array4d c4 = coeffs_.row(6 * i + 4).transpose().array();
    const Eigen::Array4d c5 = coeffs_.row(6 * i + 5).transpose().array();
    e += 36.0 * c3 * c3 * t1 + 144.0 * c3 * c4 * t2 + 240.0 * c3 * c5 * t3 + 192.0 * c4 * c4 * t3 +
         720.0 * c4 * c5 * t4 + 720.0 * c5 * c5 * t5;
    gradC.row(6 * i + 3) += (wa * (72.0 * c3 * t1 + 144.0 * c4 * t2 + 240.0 * c5 * t3)).matrix().transpose();
    gradC.row(6 * i + 4) += (wa * (144.0 * c3 * t2 + 384.0 * c4 * t3 + 720.0 * c5 * t4)).matrix().transpose();
    gradC.row(6 * i + 5) +=
        (wa * (240.0 * c3 * t3 + 720.0 * c4 * t4 + 1440.0 * c5 * t5)).matrix().transpose();
    // d/dT of int_0^T ||j||^2 is the jerk energy density at T.
    const Eigen::Array4d jerk = 6.0 * c3 + 24.0 * t1 * c4 + 60.0 * t2 * c5;
    gradT(i) += (wa * jerk * jerk).sum();
  }
  return e.matrix();
}

void Minco4::propagateGradient(const MincoCoefficients& partialByCoeffs,
                               const Eigen::VectorXd& partialByTimes, Eigen::Matrix4Xd& gradByWaypoints,
                               Eigen::VectorXd& gradByTimes) {
  adjoint_ = partialByCoeffs;
  system_.solveAdjoint(adjoint_);
  gradByWaypoints.resize(4, pieces_ - 1);
  gradByTimes = partialByTimes;
  for (int i = 0; i < pieces_; ++i) {
    const double t1 = durations_(i), t2 = t1 * t1, t3 = t2 * t1, t4 = t2 * t2;
    const int b = 6 * i;
    const auto c = coeffs_.middleRows<6>(b);
    const Eigen::RowVector4d d1 =
        c.row(1) + 2.0 * t1 * c.row(2) + 3.0 * t2 * c.row(3) + 4.0 * t3 * c.row(4) + 5.0 * t4 * c.row(5);
    const Eigen::RowVector4d d2 =
        2.0 * c.row(2) + 6.0 * t1 * c.row(3) + 12.0 * t2 * c.row(4) + 20.0 * t3 * c.row(5);
    const Eigen::RowVector4d d3 = 6.0 * c.row(3) + 24.0 * t1 * c.row(4) + 60.0 * t2 * c.row(5);
    if (i < pieces_ - 1) {
      const Eigen::RowVector4d d4 = 24.0 * c.row(4) + 120.0 * t1 * c.row(5);
      const Eigen::RowVector4d d5 = 120.0 * c.row(5);
      gradByWaypoints.col(i) = adjoint_.row(b + 5).transpose();
      // Rows b+3, b+4 are jerk and snap continuity, or (fixed head jerk, first block) the head
      // jerk, which does not depend on T, and the jerk continuity.
      const double continuity = i == 0 && headJerkFixed_ ? dotInPairs(adjoint_.row(b + 4), d4)
                                                         : dotInPairs(adjoint_.row(b + 3), d4) +
                                                               dotInPairs(adjoint_.row(b + 4), d5);
      gradByTimes(i) -= continuity + dotInPairs(adjoint_.row(b + 5), d1) +
                        dotInPairs(adjoint_.row(b + 6), d1) + dotInPairs(adjoint_.row(b + 7), d2) +
                        dotInPairs(adjoint_.row(b + 8), d3);
    } else {
      gradByTimes(i) -= dotInPairs(adjoint_.row(b + 3), d1) + dotInPairs(adjoint_.row(b + 4), d2) +
                        dotInPairs(adjoint_.row(b + 5), d3);
    }
  }
}

}  // namespace morphplan
