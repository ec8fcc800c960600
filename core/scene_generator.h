#pragma once
// Seeded generators of benchmark worlds. Same preset + seed + options = same bytes.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "core/scene.h"

namespace morphplan {

/** Options shared by the presets; defaults are the paper-like benchmark world. */
struct SceneGeneratorOptions {
  /** Field length along x, m (narrow_gaps and pillars; grasp_transport is a fixed 8 x 4 x 3 m). */
  double length = 40.0;
  /** Field width along y, m. */
  double width = 10.0;
  /** Field height along z, m (narrow_gaps only; the pillars field is 3 m high). */
  double height = 4.0;
  /** Octree resolution, m (narrow_gaps and pillars; grasp_transport uses 0.02 m). */
  double resolution = 0.1;
  /** Robot radius limits the gaps are sized against, m. */
  double rMin = 0.131, rMax = 0.211;
  /** narrow_gaps: number of walls across the corridor. */
  int wallCount = 4;
  /** Number of pillars; -1 = the preset's default (narrow_gaps: 2 per metre of length,
   *  pillars: 150 per 40 m of length). */
  int pillarCount = -1;
  /** grasp_transport: fixed ring radius while carrying the payload, m (2 r + 0.08 must be a
   *  multiple of the preset's 0.02 m resolution, i.e. r a multiple of 0.01 m). */
  double graspRadius = 0.15;
  /** Moving obstacles crossing the corridor (crossing, narrow_gaps, pillars; grasp_transport has
   *  none); -1 = the preset's default (crossing: 3, the others: 0). */
  int movingObstacles = -1;
  /** Speed of the moving obstacles, m/s (0 = they stand where they start). */
  double obstacleSpeedMps = 1.0;
};

namespace detail {

/** Deterministic random numbers for the generators: std::mt19937_64 with our own mapping to
 *  reals (the standard distributions differ between standard libraries). */
class SceneRng {
 public:
  /** Seeds the engine. */
  explicit SceneRng(std::uint64_t seed);
  /** Uniform in [0, 1), 53 random bits. */
  double unit();
  /** Uniform in [lo, hi). */
  double uniform(double lo, double hi);
  /** Uniform integer in [0, n) for n >= 1. */
  std::uint64_t below(std::uint64_t n);

 private:
  std::mt19937_64 engine_;
};

/** The presets (scene_preset_*.cpp). */
Scene generateNarrowGaps(std::uint64_t seed, const SceneGeneratorOptions& options);
Scene generateGraspTransport(std::uint64_t seed, const SceneGeneratorOptions& options);
Scene generatePillars(std::uint64_t seed, const SceneGeneratorOptions& options);
Scene generateCrossing(std::uint64_t seed, const SceneGeneratorOptions& options);

/** Where corridor crossers (addCorridorCrossers) may be placed. */
struct CrosserRegion {
  /** Range of the crossing lines along x, m. */
  double xMin = 0.0, xMax = 0.0;
  /** Height of the obstacles' centres, m. */
  double z = 1.5;
  /** x of walls to keep clear of: a crosser's line is at least `keepOut` plus its half size
   *  from each, m. */
  std::vector<double> avoidX;
  double keepOut = 1.0;
};

/** Adds `count` moving obstacles (spheres, boxes, upright cylinders) that cross the corridor
 *  along y at `speedMps`, bouncing between its sides (y in the scene bounds), named
 *  `<prefix><i>`. Seeded by `seed` alone, so the static layout drawn from the preset's own
 *  generator stays the same with and without them. */
void addCorridorCrossers(Scene& scene, int count, double speedMps, const CrosserRegion& region,
                         std::uint64_t seed, const std::string& prefix);

/** Rounds to a multiple of `step`. */
double snapTo(double x, double step);
/** `units` grid steps of `res` as a coordinate (exact decimal when res = 1/N). */
double gridCoord(double units, double res);
/** Rounds to millimetres (keeps generated YAML short). */
double roundMm(double x);
/** InputError naming `name` unless lo <= value <= hi. */
void requireRange(double value, double lo, double hi, const std::string& name);
/** A vertical cylinder primitive. */
Primitive makeCylinder(double x, double y, double z, double radius, double height);
/** An axis-aligned box primitive. */
Primitive makeBox(const Eigen::Vector3d& centre, const Eigen::Vector3d& size);
/** Rasterises the scene's primitives into its octree. */
void finishScene(Scene& scene);

}  // namespace detail

/** Names of the static presets (no moving obstacles by default; what the registry-driven
 *  test grid runs): narrow_gaps, grasp_transport, pillars. */
std::vector<std::string> scenePresetNames();

/** Names of the presets built around moving obstacles: crossing. */
std::vector<std::string> dynamicScenePresetNames();

/** Generates a preset scene. InputError for an unknown preset (listing the known ones). */
Scene generateScene(const std::string& preset, std::uint64_t seed, const SceneGeneratorOptions& options = {});

}  // namespace morphplan
