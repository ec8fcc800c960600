#pragma once
// A heading reference over time (issue 16, "look where you go"): the camera looks along body +x,
// so what the robot sees depends on its yaw. The profile is a chain of segments of constant yaw
// acceleration, so yaw and yaw rate are continuous (a replan's profile starts from the yaw and
// rate of the one it replaces) and the yaw acceleration is bounded by construction. Before the
// first knot it holds the first yaw; after the last knot it holds the last yaw at rest (the
// builder brings the rate to zero there).
#include <vector>

namespace morphplan {

/** Yaw, yaw rate and yaw acceleration at one instant (rad, rad/s, rad/s^2). */
struct YawState {
  double yaw = 0.0, rate = 0.0, acceleration = 0.0;
};

/** A piecewise-constant-acceleration yaw reference on a trajectory's own clock. */
class YawProfile {
 public:
  /** Starts at time t0 with this yaw and rate; with no segment appended (and rate 0), a
   *  constant yaw (the profile of a flight without a heading schedule). */
  explicit YawProfile(double yaw = 0.0, double rate = 0.0, double t0 = 0.0);
  /** The state at time t (seconds on the profile's clock). */
  YawState at(double t) const;
  /** Appends a segment of duration dt > 0 with this acceleration, starting where the profile
   *  ends. The last knot's rate should be zero (the profile holds at rest after it). */
  void append(double dt, double acceleration);
  /** Appends the segment that brings the rate to zero at `maxAcceleration` (none at rest). */
  void brakeToRest(double maxAcceleration);
  /** Time of the last knot, s. */
  double endTime() const { return knots_.back().t; }
  /** Largest |rate| and |acceleration| over the profile (for the limits' tests). */
  double maxRate() const;
  double maxAcceleration() const;

 private:
  struct Knot {
    double t = 0.0, yaw = 0.0, rate = 0.0, acceleration = 0.0;  // acceleration until the next knot
  };
  std::vector<Knot> knots_;
};

/** The angle wrapped into (-pi, pi]. */
double wrapAngle(double angle);

}  // namespace morphplan
