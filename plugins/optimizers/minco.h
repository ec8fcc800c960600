#pragma once
// MINCO for s = 3 (minimum jerk) in the 4-D flat output sigma = [x, y, z, r]: the quintic
// pieces that minimise the jerk energy for given interior waypoints and piece durations, found
// by one banded linear solve (O(M)), and the adjoint that carries gradients with respect to the
// coefficients back onto the waypoints and durations (Wang et al., "Geometrically constrained
// trajectory optimization for multicopters", 2022).
#include <Eigen/Core>
#include <vector>

namespace morphplan {

/** Coefficient-shaped matrices (rows: pieces x powers, columns x, y, z, r), row-major so that
 *  the four flat outputs of one row are contiguous: one 256-bit or two 128-bit registers, and
 *  every row operation of the banded solves touches one cache line. */
using MincoCoefficients = Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor>;

/** Square banded matrix with in-place LU factorisation (no pivoting: the MINCO system is
 *  ordered so every pivot is a non-zero constant or a power of a positive duration). */
class BandedSystem {
 public:
  /** Allocates an n x n matrix with `lower` sub- and `upper` super-diagonals, zeroed. */
  void create(int n, int lower, int upper);
  /** Zeroes every stored entry. */
  void reset();
  /** Entry (i, j); |i - j| must lie within the band. */
  double& operator()(int i, int j) { return data_[index(i, j)]; }
  double operator()(int i, int j) const { return data_[index(i, j)]; }
  /** Fixes the sparsity envelope from the current non-zero entries (per row the first and the
   *  last column after fill-in); factorize() calls it if nothing was analysed since create().
   *  Entries written later must lie inside this envelope. */
  void analyze();
  /** LU factorisation in place. */
  void factorize();
  /** LU factorisation in place with the forward substitution L y = B of one right-hand side
   *  done in the same pass; backSubstitute then finishes the solve. */
  void factorizeAndForward(MincoCoefficients* b);
  /** Solves U X = Y in place (after factorizeAndForward). */
  void backSubstitute(MincoCoefficients& b) const;
  /** Solves A X = B in place (after factorize). */
  void solve(MincoCoefficients& b) const;
  /** Solves A^T X = B in place (after factorize). */
  void solveAdjoint(MincoCoefficients& b) const;

 private:
  // Row-major band: row i holds columns i - lower .. i + upper contiguously, so the
  // elimination's row updates run over contiguous memory.
  int index(int i, int j) const { return i * width_ + (j - i + lower_); }
  int n_ = 0, lower_ = 0, upper_ = 0, width_ = 0;
  std::vector<double> data_;
  std::vector<int> first_, last_;  // envelope per row (analyze)
};

/** Minimum-jerk piecewise quintic in 4-D with fixed boundary states. Optionally the head jerk
 *  is fixed too (a replan stitched onto a trajectory in flight): the head then fixes p, v, a
 *  and j, and the first interior joint keeps C^3 continuity (p, v, a, j) but drops the snap
 *  continuity, which frees the one condition the extra head row needs. The system stays 6 M
 *  square and banded; every other joint keeps the minimum-jerk optimality (C^4). A jerk cannot
 *  be fixed exactly by a free minimiser of the jerk energy (it is not an essential boundary
 *  condition of the s = 3 problem), so this is a construction, not the constrained optimum;
 *  the optimizer still minimises its cost over the waypoints and durations. */
class Minco4 {
 public:
  /** Boundary states: rows position, velocity, acceleration; columns x, y, z, r. */
  using BoundaryState = Eigen::Matrix<double, 3, 4>;

  /** Sets the boundary states and the number of pieces (>= 1). */
  void setConditions(const BoundaryState& head, const BoundaryState& tail, int pieces);
  /** As above, and fixes the head jerk (columns x, y, z, r); needs pieces >= 2. */
  void setConditions(const BoundaryState& head, const Eigen::RowVector4d& headJerk, const BoundaryState& tail,
                     int pieces);
  /** Whether the head jerk is fixed (the C^3 first joint, see the class comment). */
  bool headJerkFixed() const { return headJerkFixed_; }
  /** Sets the M - 1 interior waypoints (4 x (M-1)) and the M durations; solves for the
   *  coefficients. */
  void setParameters(const Eigen::Matrix4Xd& waypoints, const Eigen::VectorXd& durations);

  /** Number of pieces. */
  int pieceCount() const { return pieces_; }
  /** Coefficients: row 6 i + k is the t^k coefficient of piece i; columns x, y, z, r. */
  const MincoCoefficients& coefficients() const { return coeffs_; }
  /** Piece durations. */
  const Eigen::VectorXd& durations() const { return durations_; }

  /** Jerk energy sum_i int_0^{T_i} ||sigma_i'''||^2 dt, per column (x, y, z, r). */
  Eigen::Vector4d energyPerColumn() const;
  /** Total jerk energy with column weights (e.g. 1 for position and radius). */
  double energy(const Eigen::Vector4d& columnWeights) const;
  /** Adds d energy / d coefficients (explicit, at fixed durations) to gradByCoeffs. */
  void addEnergyGradByCoeffs(const Eigen::Vector4d& columnWeights, MincoCoefficients& gradByCoeffs) const;
  /** Adds d energy / d T_i (explicit, at fixed coefficients) to gradByTimes. */
  void addEnergyGradByTimes(const Eigen::Vector4d& columnWeights, Eigen::VectorXd& gradByTimes) const;

  /** The three above in one pass over the pieces (the objective's and the kernel's path):
   *  adds the explicit gradients by coefficients and by durations, returns the per-column
   *  energy (unweighted, as energyPerColumn). */
  Eigen::Vector4d addEnergyWithGradients(const Eigen::Vector4d& columnWeights,
                                         MincoCoefficients& gradByCoeffs, Eigen::VectorXd& gradByTimes) const;

  /** Turns partial gradients of any cost K(c, T) into total gradients with respect to the
   *  interior waypoints (4 x (M-1)) and the durations, through the solve A(T) c = b(q). */
  void propagateGradient(const MincoCoefficients& partialByCoeffs, const Eigen::VectorXd& partialByTimes,
                         Eigen::Matrix4Xd& gradByWaypoints, Eigen::VectorXd& gradByTimes);

 private:
  /** Rows 6 i + 3, 6 i + 4: jerk and snap continuity at joint i, or for i = 0 with a fixed
   *  head jerk the head jerk and the jerk continuity. */
  void fillJerkSnapRows(int i, double t1, double t2);
  /** Writes the system matrix for durations_ (into a zeroed band). */
  void fillSystem();
  /** Fixes the band's envelope for the current piece count and head conditions. */
  void analyzeSystem();
  int pieces_ = 0;
  bool headJerkFixed_ = false;
  Eigen::RowVector4d headJerk_ = Eigen::RowVector4d::Zero();
  BoundaryState head_ = BoundaryState::Zero(), tail_ = BoundaryState::Zero();
  Eigen::VectorXd durations_;
  BandedSystem system_;
  MincoCoefficients coeffs_, adjoint_;
};

}  // namespace morphplan
