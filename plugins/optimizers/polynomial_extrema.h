#pragma once
// Real roots and extrema of a univariate polynomial on a closed interval, by recursive
// isolation: the roots of p' split [a, b] into intervals where p is monotone, so each holds at
// most one root of p, found by bisection. Exact up to the bisection tolerance for any degree;
// used to bound the trajectory between samples (limit_guard.h, the radius-range penalty).
#include <Eigen/Core>
#include <vector>

namespace morphplan {

/** Coefficients, lowest order first (c(k) multiplies t^k). */
using Polynomial = Eigen::VectorXd;

/** p(t) by Horner's rule. */
double evaluatePolynomial(const Polynomial& p, double t);

/** p'. */
Polynomial derivative(const Polynomial& p);

/** The product p q. */
Polynomial multiply(const Polynomial& p, const Polynomial& q);

/** The real roots of p in [a, b] (a <= b), ascending; a polynomial that is zero throughout
 *  has none. Each root is located to within (b - a) 1e-13. */
std::vector<double> realRoots(const Polynomial& p, double a, double b);

/** The largest degree realRootsSmall takes. */
constexpr int kSmallDegree = 8;

/** realRoots for degree <= kSmallDegree without heap allocation (the optimizer calls it per
 *  piece and objective evaluation): c[0..degree] lowest order first; writes the roots ascending
 *  into roots (room for `degree`) and returns their count. */
int realRootsSmall(const double* c, int degree, double a, double b, double* roots);

/** Smallest and largest value of p on [a, b], and where they are attained. */
struct PolynomialRange {
  double min = 0.0, max = 0.0;
  double argMin = 0.0, argMax = 0.0;
};

/** The range of p on [a, b]: p at a, b and at the roots of p' in between. */
PolynomialRange polynomialRange(const Polynomial& p, double a, double b);

}  // namespace morphplan
