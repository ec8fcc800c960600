#include "ros/plan_markers.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace morphplan::rosio {
namespace {

std_msgs::ColorRGBA radiusColour(double r, const MarkerOptions& o) {
  const double span = o.rMax - o.rMin;
  const double u = span > 0.0 ? std::clamp((r - o.rMin) / span, 0.0, 1.0) : 1.0;
  std_msgs::ColorRGBA c;
  c.r = static_cast<float>(u);
  c.g = static_cast<float>(0.2);
  c.b = static_cast<float>(1.0 - u);
  c.a = 1.0f;
  return c;
}

visualization_msgs::Marker base(const std::string& ns, int id, int type, const std::string& frameId,
                                const ros::Time& stamp) {
  visualization_msgs::Marker m;
  m.header.frame_id = frameId;
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  return m;
}

void setPose(visualization_msgs::Marker& m, const FlatSample& s, const Eigen::Vector3d& bodyOffset) {
  const Eigen::Quaterniond q(s.q(0), s.q(1), s.q(2), s.q(3));
  const Eigen::Vector3d p = s.p + q * bodyOffset;
  m.pose.position.x = p.x();
  m.pose.position.y = p.y();
  m.pose.position.z = p.z();
  m.pose.orientation.w = q.w();
  m.pose.orientation.x = q.x();
  m.pose.orientation.y = q.y();
  m.pose.orientation.z = q.z();
}

}  // namespace

std::vector<std::size_t> narrowestSamples(const std::vector<FlatSample>& samples, double rMax,
                                          double margin) {
  std::vector<std::size_t> out;
  const std::size_t n = samples.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (samples[i].r > rMax - margin) continue;
    // A plateau of equal radii counts once, at its first sample.
    if (i > 0 && samples[i - 1].r <= samples[i].r) continue;
    std::size_t j = i;
    while (j + 1 < n && samples[j + 1].r == samples[i].r) ++j;
    if (j + 1 == n || samples[j + 1].r > samples[i].r) out.push_back(i);
  }
  return out;
}

visualization_msgs::MarkerArray planMarkers(const std::vector<FlatSample>& samples,
                                            const std::optional<Payload>& payload, const std::string& frameId,
                                            const ros::Time& stamp, const MarkerOptions& options) {
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker clear = base("", 0, visualization_msgs::Marker::CUBE, frameId, stamp);
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);
  if (samples.empty()) return array;

  visualization_msgs::Marker line = base("path", 0, visualization_msgs::Marker::LINE_STRIP, frameId, stamp);
  line.scale.x = 0.03;
  for (const FlatSample& s : samples) {
    geometry_msgs::Point p;
    p.x = s.p.x();
    p.y = s.p.y();
    p.z = s.p.z();
    line.points.push_back(p);
    line.colors.push_back(radiusColour(s.r, options));
  }
  line.color = line.colors.front();
  array.markers.push_back(line);

  const double period = samples.size() > 1 ? samples[1].t - samples[0].t : 1.0;
  const auto stride = static_cast<std::size_t>(std::max(1.0, std::round(options.bodyIntervalS / period)));
  int id = 0;
  for (std::size_t i = 0; i < samples.size(); i += stride, ++id) {
    const FlatSample& s = samples[i];
    visualization_msgs::Marker body = base("body", id, visualization_msgs::Marker::CYLINDER, frameId, stamp);
    setPose(body, s, Eigen::Vector3d::Zero());
    body.scale.x = body.scale.y = 2.0 * s.r;
    body.scale.z = options.bodyHeightM;
    body.color = radiusColour(s.r, options);
    body.color.a = 0.35f;
    array.markers.push_back(body);
    if (payload) {
      const bool box = payload->shape == Payload::Shape::Box;
      visualization_msgs::Marker pm =
          base("payload", id, box ? visualization_msgs::Marker::CUBE : visualization_msgs::Marker::CYLINDER,
               frameId, stamp);
      setPose(pm, s, payload->offset);
      pm.scale.x = payload->size.x();
      pm.scale.y = box ? payload->size.y() : payload->size.x();
      pm.scale.z = payload->size.z();
      pm.color.r = 0.9f;
      pm.color.g = 0.6f;
      pm.color.b = 0.1f;
      pm.color.a = 0.6f;
      array.markers.push_back(pm);
    }
  }

  id = 0;
  for (std::size_t i : narrowestSamples(samples, options.rMax, options.narrowMarginM)) {
    const FlatSample& s = samples[i];
    visualization_msgs::Marker text =
        base("narrow", id++, visualization_msgs::Marker::TEXT_VIEW_FACING, frameId, stamp);
    setPose(text, s, Eigen::Vector3d(0.0, 0.0, 0.3));
    text.pose.orientation = geometry_msgs::Quaternion();
    text.pose.orientation.w = 1.0;
    text.scale.z = 0.15;
    text.color.r = text.color.g = text.color.b = text.color.a = 1.0f;
    char label[48];
    std::snprintf(label, sizeof label, "r = %.3f m", s.r);
    text.text = label;
    array.markers.push_back(text);
  }
  return array;
}

}  // namespace morphplan::rosio
