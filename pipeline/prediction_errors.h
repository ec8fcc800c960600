#pragma once
// How wrong a tracker's predictions were (issue 17, "report how often the prediction was wrong
// and by how much"): every scored (prediction, time) pair adds its centre error and whether the
// truth escaped the inflated predicted shape.
#include <cstddef>
#include <vector>

namespace morphplan {

/** Summary of the scored predictions. */
struct PredictionErrorStats {
  /** Scored (prediction, time) pairs. */
  std::size_t samples = 0;
  /** Pairs where the true shape was not inside the inflated prediction (the centre error
   *  exceeded the inflation, measured in the prediction shape's own metric). */
  std::size_t shapeEscapes = 0;
  /** Pairs where even the true centre was outside the inflated prediction. */
  std::size_t centreEscapes = 0;
  /** Centre error percentiles (nearest rank) and maximum, m; 0 without samples. */
  double p50M = 0.0, p95M = 0.0, maxM = 0.0;
  /** Mean centre error, m; 0 without samples. */
  double meanM = 0.0;
  /** shapeEscapes / samples (0 without samples). */
  double shapeEscapeFraction() const {
    return samples == 0 ? 0.0 : static_cast<double>(shapeEscapes) / static_cast<double>(samples);
  }
};

/** Accumulates scored predictions. */
class PredictionErrorLog {
 public:
  /** Adds one scored pair: the centre error (m) and the two escape flags. */
  void add(double centreErrorM, bool shapeEscaped, bool centreEscaped);
  /** The summary so far. */
  PredictionErrorStats stats() const;

 private:
  std::vector<double> errors_;
  std::size_t shapeEscapes_ = 0, centreEscapes_ = 0;
};

}  // namespace morphplan
