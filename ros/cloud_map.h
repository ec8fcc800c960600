#pragma once
// Occupancy maps as sensor_msgs/PointCloud2: a map cloud (one point per occupied voxel, as
// octomap_server and the planner node's own `~map_cloud` publish it) inserted into an OctoMap,
// and a loaded map turned back into such a cloud for RViz.
#include <sensor_msgs/PointCloud2.h>

#include <optional>
#include <string>

#include "core/scene.h"

namespace morphplan::rosio {

/** Builds a scene from a map cloud: every finite point marks its voxel at `resolution` occupied
 *  (no ray casting: the cloud is a map, not a scan). Bounds are `bounds` when given, else the
 *  occupied voxels' bounding box, as for a loaded .bt. InputError naming `where` when the cloud
 *  has no x/y/z float fields, no finite point, or the resolution is not positive. */
ScenePtr sceneFromCloud(const sensor_msgs::PointCloud2& cloud, double resolution,
                        const std::optional<Bounds>& bounds, const std::string& where);

/** One point per occupied voxel of the scene's octree at its finest resolution (pruned leaves
 *  expanded), in `frameId`. */
sensor_msgs::PointCloud2 sceneToCloud(const Scene& scene, const std::string& frameId, const ros::Time& stamp);

}  // namespace morphplan::rosio
