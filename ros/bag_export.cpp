#include "ros/bag_export.h"

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/JointState.h>
#include <tf2_msgs/TFMessage.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "core/errors.h"
#include "core/plan_record.h"
#include "ros/plan_markers.h"
#include "ros/plan_messages.h"

namespace morphplan::rosio {
namespace {

const char* const kFrame = "world";
const char* const kChild = "base_link";

// A track CSV (docs/CONTRACT.md "Track CSV") as named columns of numbers.
struct TrackTable {
  std::vector<std::map<std::string, double>> rows;
};

TrackTable readTrackCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open track CSV");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, "empty track CSV");
  std::vector<std::string> names;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) names.push_back(line);
  for (const char* need : {"t", "p_x", "p_y", "p_z", "v_x", "v_y", "v_z", "q_w", "q_x", "q_y", "q_z", "r"})
    if (std::find(names.begin(), names.end(), need) == names.end())
      throw InputError(path, std::string("track CSV has no column '") + need + "'");
  TrackTable table;
  std::size_t lineNo = 1;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty()) continue;
    std::map<std::string, double> row;
    std::stringstream ss(line);
    std::string cell;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (!std::getline(ss, cell, ','))
        throw InputError(path, "line " + std::to_string(lineNo) + ": fewer cells than columns");
      if (names[i] == "controller") continue;
      char* end = nullptr;
      const double x = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str() || *end != '\0')
        throw InputError(path, "line " + std::to_string(lineNo) + ": '" + cell + "' is not a number");
      row[names[i]] = x;
    }
    table.rows.push_back(std::move(row));
  }
  if (table.rows.empty()) throw InputError(path, "track CSV has no rows");
  return table;
}

void writeTrackRow(rosbag::Bag& bag, std::map<std::string, double>& row, const ros::Time& stamp) {
  nav_msgs::Odometry odom;
  odom.header.stamp = stamp;
  odom.header.frame_id = kFrame;
  odom.child_frame_id = kChild;
  odom.pose.pose.position.x = row["p_x"];
  odom.pose.pose.position.y = row["p_y"];
  odom.pose.pose.position.z = row["p_z"];
  const Eigen::Quaterniond q(row["q_w"], row["q_x"], row["q_y"], row["q_z"]);
  odom.pose.pose.orientation.w = q.w();
  odom.pose.pose.orientation.x = q.x();
  odom.pose.pose.orientation.y = q.y();
  odom.pose.pose.orientation.z = q.z();
  const Eigen::Vector3d vBody = q.conjugate() * Eigen::Vector3d(row["v_x"], row["v_y"], row["v_z"]);
  odom.twist.twist.linear.x = vBody.x();
  odom.twist.twist.linear.y = vBody.y();
  odom.twist.twist.linear.z = vBody.z();
  bag.write("/odom", stamp, odom);

  tf2_msgs::TFMessage tf;
  geometry_msgs::TransformStamped t;
  t.header = odom.header;
  t.child_frame_id = kChild;
  t.transform.translation.x = row["p_x"];
  t.transform.translation.y = row["p_y"];
  t.transform.translation.z = row["p_z"];
  t.transform.rotation = odom.pose.pose.orientation;
  tf.transforms.push_back(t);
  bag.write("/tf", stamp, tf);

  sensor_msgs::JointState joints;
  joints.header.stamp = stamp;
  joints.name = {"morph", "morph_2", "morph_3", "morph_4"};
  joints.position.assign(4, row["r"]);
  bag.write("/joint_states", stamp, joints);
}

}  // namespace

BagExportSummary exportRosbag(const std::string& bagPath, const std::string& planPath,
                              const std::string& trackCsvPath, double startTime) {
  namespace fs = std::filesystem;
  const fs::path out(bagPath);
  if (out.has_parent_path() && !fs::is_directory(out.parent_path()))
    throw InputError(bagPath, "directory does not exist");
  if (fs::is_directory(out)) throw InputError(bagPath, "is a directory");
  // Every input is read before the bag is opened.
  const PlanRecord plan = readPlanFile(planPath);
  if (plan.trajectory.empty())
    throw InputError(planPath, "plan has no trajectory (status or --frontend-only)");
  std::optional<TrackTable> track;
  if (!trackCsvPath.empty()) track = readTrackCsv(trackCsvPath);

  const ros::Time t0(startTime);
  const std::vector<FlatSample> samples = planSamples(plan);
  MarkerOptions markers;  // the default robot's radius range colours the line
  std_msgs::String status;
  status.data = planSummaryJson(plan, 0, 0.0);

  const std::string tmp = bagPath + ".tmp";
  BagExportSummary summary;
  try {
    rosbag::Bag bag(tmp, rosbag::bagmode::Write);
    bag.write("/morphplan_planner/path", t0, toPath(samples, kFrame, t0));
    bag.write("/morphplan_planner/trajectory", t0, toTrajectory(samples, kFrame, kChild, t0));
    bag.write("/morphplan_planner/radius", t0, toRadiusTrajectory(samples, kFrame, t0));
    bag.write("/morphplan_planner/markers", t0, planMarkers(samples, plan.payload, kFrame, t0, markers));
    bag.write("/morphplan_planner/status", t0, status);
    summary.planMessages = 5;
    if (track) {
      for (auto& row : track->rows) writeTrackRow(bag, row, t0 + ros::Duration(std::max(0.0, row["t"])));
      summary.trackRows = track->rows.size();
    }
    bag.close();
  } catch (const rosbag::BagException& e) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw InputError(bagPath, std::string("cannot write bag: ") + e.what());
  }
  std::error_code ec;
  fs::rename(tmp, out, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(bagPath, "cannot write file");
  }
  return summary;
}

}  // namespace morphplan::rosio
