// `morphplan export --rosbag OUT.bag PLAN.json [TRACK.csv]`: a plan (and a flight) as a rosbag.
// The bag is written by morphplan_ros_export, the ROS half built in ros/ next to this binary:
// app/ and ros/ are sibling floors, so the command hands over to that program instead of
// linking it, and this command builds without ROS (then --rosbag is an input error).
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

#include "app/command.h"
#include "core/errors.h"

namespace morphplan::app {
namespace {

struct ExportArgs {
  std::string rosbag, plan, track;
};

int runExport(const ExportArgs& a) {
#ifndef MORPHPLAN_WITH_ROS
  (void)a;
  throw InputError("--rosbag", "morphplan was built without ROS (install the ROS packages and rebuild)");
#else
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path helper = (ec ? fs::path() : self.parent_path()) / "morphplan_ros_export";
  if (ec || !fs::exists(helper))
    throw InputError("--rosbag",
                     "morphplan_ros_export is missing next to the morphplan binary (build the whole tree)");
  std::vector<std::string> args = {helper.string(), a.rosbag, a.plan};
  if (!a.track.empty()) args.push_back(a.track);
  std::vector<char*> argv;
  for (std::string& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  std::cout.flush();
  execv(argv[0], argv.data());  // only returns on failure
  throw InputError("--rosbag", "cannot run " + helper.string());
#endif
}

static CommandRegistrar reg({"", "export", "Export a plan (and a track CSV) for other tools: --rosbag",
                             [](CLI::App& cmd) {
                               auto a = std::make_shared<ExportArgs>();
                               cmd.add_option("--rosbag", a->rosbag, "ROS 1 bag to write")->required();
                               cmd.add_option("plan", a->plan, "Plan JSON")->required();
                               cmd.add_option("track", a->track, "Track CSV of a flight (morphplan track)");
                               return std::function<int()>([a] { return runExport(*a); });
                             }});

}  // namespace
}  // namespace morphplan::app
