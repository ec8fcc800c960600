#include "plugins/optimizers/polynomial_extrema.h"

#include <algorithm>
#include <cmath>

namespace morphplan {

double evaluatePolynomial(const Polynomial& p, double t) {
  double v = 0.0;
  for (Eigen::Index k = p.size() - 1; k >= 0; --k) v = v * t + p(k);
  return v;
}

Polynomial derivative(const Polynomial& p) {
  if (p.size() <= 1) return Polynomial::Zero(1);
  Polynomial d(p.size() - 1);
  for (Eigen::Index k = 1; k < p.size(); ++k) d(k - 1) = static_cast<double>(k) * p(k);
  return d;
}

Polynomial multiply(const Polynomial& p, const Polynomial& q) {
  Polynomial r = Polynomial::Zero(p.size() + q.size() - 1);
  for (Eigen::Index i = 0; i < p.size(); ++i)
    for (Eigen::Index j = 0; j < q.size(); ++j) r(i + j) += p(i) * q(j);
  return r;
}

namespace {

// Drops leading coefficients that are zero: the recursion's depth is the true degree.
Polynomial trimmed(const Polynomial& p) {
  Eigen::Index n = p.size();
  while (n > 1 && p(n - 1) == 0.0) --n;
  return p.head(n);
}

// The root of p in [lo, hi], where p is monotone and p(lo), p(hi) differ in sign (or one is 0).
double bisect(const Polynomial& p, double lo, double hi, double flo, double tolerance) {
  for (int it = 0; it < 200 && hi - lo > tolerance; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double fm = evaluatePolynomial(p, mid);
    if (fm == 0.0) return mid;
    if ((fm < 0.0) == (flo < 0.0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace

namespace {

double hornerSmall(const double* c, int degree, double t) {
  double v = c[degree];
  for (int k = degree - 1; k >= 0; --k) v = v * t + c[k];
  return v;
}

// The root in [lo, hi] (p monotone there, sign change): Newton steps, safeguarded by bisection
// whenever a step leaves the bracket, so it converges in a few steps where bisection needs ~45.
double bisectSmall(const double* c, int degree, double lo, double hi, double flo, double tolerance) {
  double t = 0.5 * (lo + hi);
  for (int it = 0; it < 200 && hi - lo > tolerance; ++it) {
    double f = c[degree], df = 0.0;
    for (int k = degree - 1; k >= 0; --k) {
      df = df * t + f;
      f = f * t + c[k];
    }
    if (f == 0.0) return t;
    if ((f < 0.0) == (flo < 0.0)) {
      lo = t;
      flo = f;
    } else {
      hi = t;
    }
    const double newton = df != 0.0 ? t - f / df : lo - 1.0;
    const double next = newton > lo && newton < hi ? newton : 0.5 * (lo + hi);
    if (std::abs(next - t) <= tolerance) return next;
    t = next;
  }
  return t;
}

}  // namespace

int realRootsSmall(const double* input, int degree, double a, double b, double* roots) {
  while (degree > 0 && input[degree] == 0.0) --degree;
  if (degree <= 0 || b < a) return 0;
  if (degree == 1) {
    const double t = -input[0] / input[1];
    if (t >= a && t <= b) {
      roots[0] = t;
      return 1;
    }
    return 0;
  }
  // The same isolation as realRoots, on stack arrays.
  double d[kSmallDegree], critical[kSmallDegree];
  for (int k = 1; k <= degree; ++k) d[k - 1] = k * input[k];
  const int nc = realRootsSmall(d, degree - 1, a, b, critical);
  double knots[kSmallDegree + 2];
  int nk = 0;
  knots[nk++] = a;
  for (int i = 0; i < nc; ++i)
    if (critical[i] > knots[nk - 1]) knots[nk++] = critical[i];
  if (b > knots[nk - 1]) knots[nk++] = b;
  const double tolerance = std::max(b - a, 1e-300) * 1e-13;
  int count = 0;
  double fPrev = hornerSmall(input, degree, knots[0]);
  if (fPrev == 0.0) roots[count++] = knots[0];
  for (int i = 1; i < nk && count < degree; ++i) {
    const double f = hornerSmall(input, degree, knots[i]);
    if (f == 0.0) {
      if (count == 0 || roots[count - 1] < knots[i]) roots[count++] = knots[i];
    } else if (fPrev != 0.0 && (f < 0.0) != (fPrev < 0.0)) {
      roots[count++] = bisectSmall(input, degree, knots[i - 1], knots[i], fPrev, tolerance);
    }
    fPrev = f;
  }
  return count;
}

std::vector<double> realRoots(const Polynomial& input, double a, double b) {
  if (input.size() - 1 <= kSmallDegree && input.size() >= 1) {
    double roots[kSmallDegree];
    const int n = realRootsSmall(input.data(), static_cast<int>(input.size()) - 1, a, b, roots);
    return std::vector<double>(roots, roots + n);
  }
  const Polynomial p = trimmed(input);
  std::vector<double> roots;
  if (p.size() <= 1 || b < a) return roots;
  if (p.size() == 2) {
    const double t = -p(0) / p(1);
    if (t >= a && t <= b) roots.push_back(t);
    return roots;
  }
  // Between consecutive critical points p is monotone: at most one root each.
  std::vector<double> knots{a};
  for (double c : realRoots(derivative(p), a, b))
    if (c > knots.back()) knots.push_back(c);
  if (b > knots.back()) knots.push_back(b);
  const double tolerance = std::max(b - a, 1e-300) * 1e-13;
  double fPrev = evaluatePolynomial(p, knots.front());
  if (fPrev == 0.0) roots.push_back(knots.front());
  for (std::size_t i = 1; i < knots.size(); ++i) {
    const double f = evaluatePolynomial(p, knots[i]);
    if (f == 0.0) {
      if (roots.empty() || roots.back() < knots[i]) roots.push_back(knots[i]);
    } else if (fPrev != 0.0 && (f < 0.0) != (fPrev < 0.0)) {
      roots.push_back(bisect(p, knots[i - 1], knots[i], fPrev, tolerance));
    }
    fPrev = f;
  }
  return roots;
}

PolynomialRange polynomialRange(const Polynomial& p, double a, double b) {
  PolynomialRange range;
  range.min = range.max = evaluatePolynomial(p, a);
  range.argMin = range.argMax = a;
  auto consider = [&](double t) {
    const double v = evaluatePolynomial(p, t);
    if (v < range.min) {
      range.min = v;
      range.argMin = t;
    }
    if (v > range.max) {
      range.max = v;
      range.argMax = t;
    }
  };
  for (double t : realRoots(derivative(p), a, b)) consider(t);
  consider(b);
  return range;
}

}  // namespace morphplan
