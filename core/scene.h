#pragma once
// A planning scene: an occupancy map (loaded OctoMap, or primitives rasterised into one),
// the bounds planners may use, and a start and goal. Loaded from YAML or a raw .bt/.ot.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/dynamic_obstacle.h"
#include "core/payload.h"

namespace octomap {
class OcTree;
}

namespace morphplan {

/** Axis-aligned box in world coordinates, metres. */
struct Bounds {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  /** True when p lies inside (inclusive). */
  bool contains(const Eigen::Vector3d& p) const;
  /** max - min. */
  Eigen::Vector3d size() const { return max - min; }
};

/** One obstacle primitive of a scene YAML. */
struct Primitive {
  /** box: centre + size; cylinder: centre + radius + height (vertical axis);
   *  wall: a slab (centre, size) with rectangular or cross-shaped openings cut out. */
  enum class Kind { Box, Cylinder, Wall };
  /** An opening in a wall, in the wall's plane: centre, width (horizontal), height (vertical);
   *  a cross is the union of a width x armHeight and an armWidth x height rectangle. */
  struct Gap {
    enum class Shape { Rectangle, Cross };
    Shape shape = Shape::Rectangle;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double width = 0.0, height = 0.0;
    double armWidth = 0.0, armHeight = 0.0;  // cross only
    /** Cross only: vertical offset of the width x armHeight bar's centre above `centre`
     *  (the armWidth x height bar is centred on `centre`), m. */
    double armOffset = 0.0;
  };
  Kind kind = Kind::Box;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box / wall extents
  double radius = 0.0, height = 0.0;               // cylinder
  std::vector<Gap> gaps;                           // wall only
};

/** Start or goal: position and (optionally) radius, velocity zero. */
struct EndpointState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /** Radius at the endpoint; when absent, r_max of the robot. */
  std::optional<double> radius;
};

/** Wall time spent loading a scene, s: what `plan --timings` and `bench maps` report as the
 *  "read" and "octree" stages. Measured, so not part of the scene's content. */
struct SceneLoadTimes {
  /** Reading and parsing: the YAML, the map file's bytes and the check of their structure. */
  double readS = 0.0;
  /** Building the octree: decoding the map file's nodes, or rasterising the primitives. */
  double octreeS = 0.0;
};

/** A loaded scene. The octree is shared so collision models can hold on to it. */
struct Scene {
  /** Scene name (file stem unless the YAML says otherwise). */
  std::string name;
  /** Path it was loaded from (YAML or .bt/.ot). */
  std::string sourcePath;
  /** Map file the octree came from, when not rasterised from primitives. */
  std::string mapPath;
  /** Region planners may use. */
  Bounds bounds;
  /** Octree resolution, m. */
  double resolution = 0.1;
  /** Occupancy map. Never null after loading. */
  std::shared_ptr<octomap::OcTree> octree;
  /** XXH64 of the bytes of the map file `octree` was read from, valid while mapDigestTree ==
   *  octree.get() (a scene whose octree is replaced drops it by itself); 0: none (rasterised
   *  primitives). It keys the distance-field cache without rasterising the map, so code that
   *  edits `octree` in place must reset it to 0. */
  std::uint64_t mapDigest = 0;
  /** The tree mapDigest describes. */
  const octomap::OcTree* mapDigestTree = nullptr;
  /** Primitives the octree was rasterised from (empty for loaded maps). */
  std::vector<Primitive> primitives;
  /** Start and goal, when the scene defines them. */
  std::optional<EndpointState> start, goal;
  /** Payload carried in this scene (grasp-transport scenes), if any. */
  std::optional<Payload> payload;
  /** Fixed ring radius while carrying the payload (grasp-transport scenes), m. */
  std::optional<double> graspRadius;
  /** Obstacles that move (`dynamic_obstacles:`); not in the octree, which holds the static
   *  map only. */
  std::vector<DynamicObstacle> dynamicObstacles;
  /** How long loading took (zero for scenes built in memory). */
  SceneLoadTimes loadTimes;
  /** Number of occupied leaves. */
  std::size_t occupiedLeafCount() const;
};

/** Shared ownership of a loaded scene. */
using ScenePtr = std::shared_ptr<const Scene>;

/** Loads a scene YAML or a raw .bt/.ot map (bounds from the map, no start/goal).
 *  InputError naming the file (and field) on every fault: missing, unreadable, malformed,
 *  corrupt octree, empty map, NaN numbers, start/goal outside the bounds. */
ScenePtr loadScene(const std::string& path);

/** Rasterises primitives into a new octree at `resolution` (occupied voxels only). */
std::shared_ptr<octomap::OcTree> rasterisePrimitives(const std::vector<Primitive>& primitives,
                                                     const Bounds& bounds, double resolution);

/** Writes the scene YAML (and the octree as `<name>.bt` next to it). Byte-stable. */
void saveScene(const Scene& scene, const std::string& yamlPath);

/** The scene YAML text saveScene writes (map.file = `mapFile`), without touching the disk. */
std::string sceneToYaml(const Scene& scene, const std::string& mapFile);

/** Shortest decimal text that reads back as the same double ("0.1", not "0.10000000000000001"). */
std::string shortestDecimal(double x);

/** Reads an OctoMap .bt (binary) or .ot (full) file into an OcTree. The file's structure is
 *  checked before OctoMap sees it, so a truncated or corrupt file is an InputError naming
 *  the file instead of a crash, a hang or a silently partial map. */
std::shared_ptr<octomap::OcTree> readOctreeFile(const std::string& path);
/** readOctreeFile that also adds its wall time to `times`: reading and checking the bytes to
 *  readS, decoding the nodes into the tree to octreeS; and, given `bytesDigest`, stores there
 *  the XXH64 of the file's bytes (Scene::mapDigest). */
std::shared_ptr<octomap::OcTree> readOctreeFile(const std::string& path, SceneLoadTimes& times,
                                                std::uint64_t* bytesDigest = nullptr);

/** True when the voxel centre `p` lies inside the primitive (for walls: the slab minus its gaps). */
bool primitiveContains(const Primitive& primitive, const Eigen::Vector3d& p);

/** Axis-aligned bounding box of a primitive. */
Bounds primitiveBounds(const Primitive& primitive);

}  // namespace morphplan
