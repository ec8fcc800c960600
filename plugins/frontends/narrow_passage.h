#pragma once
// Narrow-passage subgoals of the shape-adaptive kinodynamic A*: stretches of the guide path where
// the full-size body does not fit are turned into straight, centred passages (entry and exit
// poses, axis, the largest radius that keeps the margin), so the search can thread them with an
// analytic shot plus a constant-velocity segment instead of hoping its lattice hits a window a
// few centimetres wide. Uses only the distance field and the full-shape clearance (any map).
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "collision/shape_clearance.h"
#include "plugins/frontends/guide_distance_field.h"

namespace morphplan {

/** A straight passage traversed at constant radius. */
struct NarrowPassage {
  /** Entry and exit body positions; the axis (unit, entry to exit). */
  Eigen::Vector3d entry = Eigen::Vector3d::Zero(), exit = Eigen::Vector3d::Zero(),
                  axis = Eigen::Vector3d::UnitX();
  /** The centred narrowest point. */
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  /** Radius held along the passage (largest keeping margin + slack at every sample), m. */
  double radius = 0.0;
  /** Smallest full-shape clearance at `radius` along the samples, m. */
  double minClearance = 0.0;
  /** Guide distance-to-go of the entry (orders passages along the route). */
  double guideDistance = 0.0;
};

/** Parameters of the passage finder. */
struct NarrowPassageOptions {
  /** Radius range of the mode, safety margin, m. */
  double rLo = 0.131, rHi = 0.211, margin = 0.05;
  /** The ends are where the body at rHi keeps margin + freeSlack, m. */
  double freeSlack = 0.03;
  /** Fixed radius (rLo == rHi): a stretch is a passage where the body keeps less than margin +
   *  fixedSlack (its centre's window is a few centimetres), and ends where it keeps that, m. */
  double fixedSlack = 0.05;
  /** Clearance slack kept above the margin along the passage at its radius, m. */
  double slack = 0.003;
  /** Sample spacing along the axis and longest half-length of a passage, m. */
  double step = 0.02, maxHalfLength = 1.5;
};

/** Full-shape clearance of the body at (p, r) including the scene bounds (negative outside). */
using StateClearanceFn = std::function<double(const Eigen::Vector3d&, double)>;

/** Walks the guide's descent path from `start`, finds the stretches whose cell clearance is below
 *  rHi + margin, centres each by ascending the full-shape clearance at rLo in the plane across
 *  the path (the axis from the field gradients on both sides), and returns the passages that a
 *  body of radius >= rLo traverses straight, in route order (start to goal). Stretches touching
 *  the start or the goal, and stretches the straight centred line cannot traverse, are skipped.
 *  With a fixed radius (rLo == rHi) the passages are the stretches where that body fits with
 *  less than fixedSlack to spare. `blocked`, when given, receives the tightest sample of each
 *  stretch that no straight body of radius >= rLo traverses: a gap the guide's coarse openness
 *  test admitted that the body does not pass, where the search would flood (the caller may close
 *  it in the guide, GuideDistanceField::setClosedBlocks). */
std::vector<NarrowPassage> findNarrowPassages(const GuideDistanceField& guide,
                                              const ShapeClearance& clearance,
                                              const StateClearanceFn& stateClearance,
                                              const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                                              const NarrowPassageOptions& options,
                                              std::vector<Eigen::Vector3d>* blocked = nullptr);

/** Moves p in the plane through p orthogonal to `axis` to (locally) maximise the full-shape
 *  clearance at radius r: projected gradient ascent with step control. Returns the clearance. */
double centreInPlane(const ShapeClearance& clearance, const StateClearanceFn& stateClearance,
                     Eigen::Vector3d& p, const Eigen::Vector3d& axis, double r);

}  // namespace morphplan
