#include "plugins/frontends/astar_path_builder.h"

#include <algorithm>
#include <cmath>

#include "plugins/frontends/frontend_common.h"

namespace morphplan {

using Vec4 = Eigen::Vector4d;

namespace {

/** Chords per waypoint interval summed into the path length. */
constexpr int kChords = 8;

// The cubic `shot` from (p0, v0), starting at time t: a waypoint every output_dt (the last one
// exactly the end state (endP, endV)) and its length added to `length`.
void appendShot(const Vec4& p0, const Vec4& v0, const CubicShot& shot, double t, const Vec4& endP,
                const Vec4& endV, double outputDt, std::vector<Waypoint>& out, double& length) {
  const int pieces = std::max(1, static_cast<int>(std::ceil(shot.T / outputDt - 1e-9)));
  Eigen::Vector3d prev = p0.head<3>();
  for (int i = 1; i <= pieces * kChords; ++i) {
    const double s = shot.T * i / (pieces * kChords);
    const Vec4 x = p0 + v0 * s + shot.c2 * s * s + shot.c3 * s * s * s;
    length += (x.head<3>() - prev).norm();
    prev = x.head<3>();
    if (i % kChords != 0) continue;
    const Vec4 v = v0 + 2.0 * shot.c2 * s + 3.0 * shot.c3 * s * s;
    out.push_back(i == pieces * kChords ? kinodynamicWaypoint(t + shot.T, endP, endV)
                                        : kinodynamicWaypoint(t + s, x, v));
  }
}

// A passage edge from `parent` to `node` starting at time t: the shot to the entry, then the
// straight segment to the exit (node's state). Returns the time at the node.
double appendPassageEdge(const AStarNode& parent, const AStarNode& node, const PassageEdge& edge, double t,
                         double outputDt, std::vector<Waypoint>& out, double& length) {
  appendShot(parent.p, parent.v, edge.shot, t, edge.entry, edge.entryVel, outputDt, out, length);
  t += edge.shot.T;
  const int segPieces = std::max(1, static_cast<int>(std::ceil(edge.segmentT / outputDt - 1e-9)));
  for (int i = 1; i < segPieces; ++i) {
    const double s = edge.segmentT * i / segPieces;
    out.push_back(kinodynamicWaypoint(t + s, edge.entry + edge.entryVel * s, edge.entryVel));
  }
  length += (node.p - edge.entry).head<3>().norm();
  t += edge.segmentT;
  out.push_back(kinodynamicWaypoint(t, node.p, node.v));
  return t;
}

// Adds the length of the constant-acceleration primitive from `parent` to `node`.
void addPrimitiveLength(const AStarNode& parent, const AStarNode& node, double& length) {
  Eigen::Vector3d prev = parent.p.head<3>();
  for (int i = 1; i <= kChords; ++i) {
    const double s = node.duration * i / kChords;
    const Eigen::Vector3d q = (parent.p + parent.v * s + 0.5 * node.input * s * s).head<3>();
    length += (q - prev).norm();
    prev = q;
  }
}

}  // namespace

void buildAStarPath(const AStarNodePool& pool, const std::vector<PassageEdge>& passageEdges, int last,
                    const CubicShot& shot, const Vec4& goal, double outputDt, FrontEndResult& result) {
  std::vector<int> chain;
  for (int i = last; i >= 0; i = pool[i].parent) chain.push_back(i);
  std::reverse(chain.begin(), chain.end());
  std::vector<Waypoint>& out = result.waypoints;
  double t = 0.0, length = 0.0;
  for (std::size_t k = 0; k < chain.size(); ++k) {
    const AStarNode& n = pool[chain[k]];
    if (k > 0 && n.macro >= 0) {
      const PassageEdge& edge = passageEdges[static_cast<std::size_t>(n.macro)];
      t = appendPassageEdge(pool[n.parent], n, edge, t, outputDt, out, length);
      continue;
    }
    if (k > 0) {
      t += n.duration;
      addPrimitiveLength(pool[n.parent], n, length);
    }
    out.push_back(kinodynamicWaypoint(t, n.p, n.v));
  }
  const AStarNode& n = pool[last];
  appendShot(n.p, n.v, shot, t, goal, Vec4::Zero(), outputDt, out, length);
  result.stats.cost = n.g + shot.cost;
  result.stats.pathLength = length;
}

}  // namespace morphplan
