#pragma once
// Tracks moving obstacles from a range sensor's labelled returns (issue 17, "sensed" motion in
// `fly`). Each scan's moving returns (RangeScan::movingHits) are grouped into detections (by
// label; unlabelled returns by proximity), each detection gives a centre estimate, detections are
// associated to tracks (by label, else by the nearest predicted centre inside a gate) and each
// track is a constant-velocity Kalman filter on the centre. Predictions are DynamicObstacles with
// constant velocity whose size is inflated by a radius that grows with the prediction time.
// With the scene bounds known (ObstacleTrackerConfig::bounds), a track's centre is kept in
// the bounds shrunk by its shape: the filter is mirrored when its prediction crosses a face (a
// bounce: without it the filter needs several scans to turn round) and predictions are Bounce
// motions that reflect off the faces (a constant-velocity line runs on through the wall; on the
// crossing preset that made 11-29 % of predictions wrong). This assumes every obstacle stays
// inside the bounds; one that leaves them is predicted to come back (conservative, not exact).
//
// Centre estimate: the centroid of a detection's returns pushed back along the view ray (origin
// to centroid) by the mean depth of a visible surface behind the plane through the centre: 2/3 r
// for a sphere seen by parallel rays, pi/4 r for a cylinder (horizontally), half the box's size
// along the view ray's dominant axis. The bias this leaves is measured in tests/tracking and
// docs/BENCHMARKS.md (session 6). The obstacle's shape class and size are assumed known per label
// (from the perception front-end that labels the returns); unlabelled detections get a default.
#include <Eigen/Core>
#include <limits>
#include <optional>
#include <vector>

#include "core/dynamic_obstacle.h"
#include "core/scene.h"
#include "pipeline/constant_velocity_filter.h"
#include "pipeline/prediction_errors.h"
#include "sim/range_sensor.h"

namespace morphplan {

/** Settings of ObstacleTracker. */
struct ObstacleTrackerConfig {
  /** The filters' noise. */
  ConstantVelocityNoise noise;
  /** Shape templates by label (shape class and size; the motion is ignored). A label without a
   *  template uses `unlabelledShape`. */
  std::vector<DynamicObstacle> shapes;
  /** The shape assumed for unlabelled detections (default: a 0.3 m sphere). */
  DynamicObstacle unlabelledShape = defaultUnlabelledShape();
  /** Unlabelled returns closer than this to each other form one detection, m (about two ray
   *  spacings of the shipped camera at 4 m). An unlabelled detection inside the gate of a track
   *  already matched in the same scan is taken as a fragment of it and ignored. */
  double clusterDistanceM = 0.6;
  /** Association gate: a detection joins a track whose predicted centre is within
   *  gateM + gateSigmas * (the prediction's position std), m. */
  double gateM = 0.5;
  double gateSigmas = 3.0;
  /** Inflation of a prediction for horizon T: marginM + inflationSigmas * the position std at
   *  the end of the horizon (from the filter's propagated covariance) + inflationGrowthMps * the
   *  time from the last observation to the end of the horizon, m. */
  double inflationSigmas = 3.0;
  double marginM = 0.05;
  /** Growth of the inflation radius with the prediction time, m/s (>= 0; 0: the covariance
   *  alone). It covers what the constant-velocity model cannot: turns, speed changes. */
  double inflationGrowthMps = 0.0;
  /** The obstacles' speed bound, m/s (> 0; infinity: none). A young track's velocity is
   *  barely known (initialVelocityStdMps): its covariance spread is capped at what the bound
   *  allows, inflationSigmas * the position std now + (bound + |estimated velocity|) * dt,
   *  since the true centre cannot be farther than that from the extrapolated one. */
  double maxObstacleSpeedMps = std::numeric_limits<double>::infinity();
  /** A track not observed for longer than this is dropped, s. */
  double dropAfterS = 1.0;
  /** The box every obstacle stays inside (the scene bounds), if known. With it a track's
   *  centre is kept inside the box shrunk by the shape's half extents: the filter is reflected
   *  when its prediction crosses a face (the obstacle bounced), and predictions reflect off the
   *  faces (Bounce motion) instead of running through them. */
  std::optional<Bounds> bounds;

  /** A 0.3 m sphere. */
  static DynamicObstacle defaultUnlabelledShape();
};

/** One tracked obstacle. */
struct ObstacleTrack {
  /** Stable id, in creation order. */
  int id = 0;
  /** The label of its last detection (-1 unlabelled). */
  int label = -1;
  /** Shape class and size (motion unused). */
  DynamicObstacle shape;
  /** The centre filter (its time is the last observation's). */
  ConstantVelocityFilter filter;
  /** Observations fused so far. */
  int observations = 1;
};

/** The tracker. Deterministic: the same scans give the same tracks and predictions. */
class ObstacleTracker {
 public:
  /** @param config settings (see ObstacleTrackerConfig). */
  explicit ObstacleTracker(ObstacleTrackerConfig config = {});

  /** The true obstacles (simulation only): when set, every update scores the earlier
   *  predictions that cover its time against the true centres (label = index into `truth`;
   *  an unlabelled track is compared with the nearest true centre). */
  void setTruth(std::vector<DynamicObstacle> truth);

  /** Scores the earlier predictions at `timeS` (when the truth is set), fuses the scan's moving
   *  returns and drops tracks unseen for dropAfterS. A blind scan only scores and drops. */
  void update(const RangeScan& scan, double timeS);

  /** One constant-velocity obstacle per track, valid for [fromS, fromS + horizonS]: the centre
   *  extrapolated from the filter and the size inflated by the inflation at fromS + horizonS
   *  (conservative over the whole horizon). With `keep` the prediction is kept for scoring. */
  std::vector<DynamicObstacle> predict(double fromS, double horizonS, bool keep = true);

  /** The prediction errors scored so far. */
  PredictionErrorStats errors() const { return errors_.stats(); }
  /** Tracks created so far (live or dropped). */
  int tracksCreated() const { return nextId_; }
  /** The live tracks, in id order. */
  const std::vector<ObstacleTrack>& tracks() const { return tracks_; }
  /** The settings. */
  const ObstacleTrackerConfig& config() const { return config_; }

  /** The centre estimate of one detection: the returns' centroid pushed back along the ray from
   *  `origin` by the shape's mean visible depth (see the file comment). */
  static Eigen::Vector3d centreEstimate(const std::vector<Eigen::Vector3d>& returns,
                                        const Eigen::Vector3d& origin, const DynamicObstacle& shape);
  /** The inflation of a track's prediction `dtS` after its last observation, m. */
  double inflationAfter(const ObstacleTrack& track, double dtS) const;

 private:
  struct Detection {
    int label;
    Eigen::Vector3d centre;
  };
  struct Prediction {
    int label;
    double fromS, untilS, inflationM;
    DynamicObstacle obstacle;  // inflated
  };

  std::vector<Detection> detect(const RangeScan& scan) const;
  const DynamicObstacle& shapeFor(int label) const;
  void associate(const std::vector<Detection>& detections, double timeS);
  int nearestTrack(const Eigen::Vector3d& centre, double timeS, const std::vector<bool>& taken) const;
  void score(double timeS);
  /** The box the centre of `shape` stays inside (config bounds shrunk by its half extents; an
   *  axis too short for the shape gets no faces). */
  void centreBox(const DynamicObstacle& shape, Eigen::Vector3d& lo, Eigen::Vector3d& hi) const;
  /** Moves the track's filter to timeS, reflected off the faces its prediction crossed. */
  void reflectAtFaces(ObstacleTrack& track, double timeS) const;

  ObstacleTrackerConfig config_;
  std::vector<ObstacleTrack> tracks_;
  std::vector<DynamicObstacle> truth_;
  std::vector<Prediction> predictions_;
  PredictionErrorLog errors_;
  int nextId_ = 0;
};

}  // namespace morphplan
