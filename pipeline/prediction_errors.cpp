#include "pipeline/prediction_errors.h"

#include <algorithm>
#include <cmath>

namespace morphplan {

namespace {

// Nearest-rank percentile of sorted values (q in (0, 1]).
double nearestRank(const std::vector<double>& sorted, double q) {
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::min(std::max<std::size_t>(rank, 1), sorted.size()) - 1];
}

}  // namespace

void PredictionErrorLog::add(double centreErrorM, bool shapeEscaped, bool centreEscaped) {
  errors_.push_back(centreErrorM);
  shapeEscapes_ += shapeEscaped ? 1 : 0;
  centreEscapes_ += centreEscaped ? 1 : 0;
}

PredictionErrorStats PredictionErrorLog::stats() const {
  PredictionErrorStats s;
  s.samples = errors_.size();
  s.shapeEscapes = shapeEscapes_;
  s.centreEscapes = centreEscapes_;
  if (errors_.empty()) return s;
  std::vector<double> sorted = errors_;
  std::sort(sorted.begin(), sorted.end());
  s.p50M = nearestRank(sorted, 0.50);
  s.p95M = nearestRank(sorted, 0.95);
  s.maxM = sorted.back();
  double sum = 0.0;
  for (double e : sorted) sum += e;  // ascending: the small terms first
  s.meanM = sum / static_cast<double>(sorted.size());
  return s;
}

}  // namespace morphplan
