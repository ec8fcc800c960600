// `morphplan view`: one self-contained HTML page (no server, opens from file://) showing plans,
// their scene and tracking logs. This file reads and checks the inputs and writes the page;
// the page itself (data JSON and HTML) is app/view_page.h.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/command.h"
#include "app/fly_view.h"
#include "app/view_obstacles.h"
#include "app/view_page.h"
#include "core/errors.h"
#include "core/plan_record.h"
#include "core/scene.h"

namespace morphplan::app {
namespace {

namespace fs = std::filesystem;

/** True when a and b agree to within a millimetre (bounds printed with a few decimals). */
bool sameBounds(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a - b).cwiseAbs().maxCoeff() < 1e-3;
}

/** The plan must come from the scene shown: name and bounds recorded in it must match. */
void checkSameScene(const PlanRecord& plan, const std::string& planPath, const Scene& scene,
                    const std::string& scenePath) {
  if (!plan.sceneName.empty() && !scene.name.empty() && plan.sceneName != scene.name)
    throw InputError(planPath, "planned in scene '" + plan.sceneName + "', not in the map shown ('" +
                                   scene.name + "', " + scenePath + ")");
  const bool recorded =
      plan.boundsMin != Eigen::Vector3d::Zero() || plan.boundsMax != Eigen::Vector3d::Zero();
  if (recorded &&
      (!sameBounds(plan.boundsMin, scene.bounds.min) || !sameBounds(plan.boundsMax, scene.bounds.max)))
    throw InputError(planPath, "planned in other scene bounds than the map shown (" + scenePath + ")");
}

struct ViewOptions {
  std::vector<std::string> plans;
  std::string scene, out, title;
  std::vector<std::string> logs;
  /** `morphplan fly` output folder (needs --scene). */
  std::string fly;
  std::size_t maxBoxes = 60000;
};

/** Resolves the scene path recorded in a plan: as written, else relative to the plan file. */
std::string resolveRecordedScene(const std::string& recorded, const std::string& planPath) {
  if (recorded.empty()) throw InputError(planPath, "records no scene path; pass --scene FILE");
  if (fs::exists(recorded)) return recorded;
  const fs::path beside = fs::path(planPath).parent_path() / recorded;
  if (fs::exists(beside)) return beside.string();
  throw InputError(planPath, "its scene '" + recorded + "' does not exist; pass --scene FILE");
}

/** `view --fly DIR --scene FILE`: the flight's committed trajectories, its log and timeline. */
int runFlyView(const ViewOptions& opt) {
  if (opt.scene.empty()) throw InputError("--fly", "needs --scene FILE (the true scene flown)");
  if (!opt.plans.empty()) throw InputError("--fly", "shows one flight; plan files cannot be added to it");
  if (!fs::is_regular_file(opt.scene)) throw InputError(opt.scene, "no such file");
  const ScenePtr scene = loadScene(opt.scene);
  FlyView view = readFlyView(opt.fly);
  nlohmann::json data = viewPageData(*scene, {}, {}, opt.logs, opt.title, opt.maxBoxes);
  data["logs"].push_back(view.log);
  data["fly"] = view.timeline;
  // The flight is longer than any plan: the moving obstacles are sampled over all of it.
  data["duration_s"] = pageDurationS(data, *scene);
  data["scene"]["moving_obstacles"] = movingObstaclesJson(*scene, data["duration_s"].get<double>());
  const std::string html = viewPageHtml(data);
  writeFileAtomically(opt.out, html);
  std::cerr << "view: flight " << opt.fly << ", " << view.timeline["trajectories"].size()
            << " committed trajectories, " << view.timeline["events"].size() << " events, "
            << view.timeline["reveals_total"] << " revealed voxels -> " << opt.out << " ("
            << html.size() / 1024 << " KiB)\n";
  return 0;
}

int runView(const ViewOptions& opt) {
  if (!opt.fly.empty()) return runFlyView(opt);
  if (opt.plans.empty() && opt.scene.empty())
    throw InputError("view", "give plan JSON files and/or --scene FILE");
  std::vector<PlanRecord> plans;
  for (const auto& path : opt.plans) {
    if (!fs::is_regular_file(path)) throw InputError(path, "no such file");
    plans.push_back(readPlanFile(path));
  }
  const std::string scenePath =
      opt.scene.empty() ? resolveRecordedScene(plans.front().scenePath, opt.plans.front()) : opt.scene;
  if (!fs::is_regular_file(scenePath)) throw InputError(scenePath, "no such file");
  const ScenePtr scene = loadScene(scenePath);
  for (std::size_t i = 0; i < plans.size(); ++i) checkSameScene(plans[i], opt.plans[i], *scene, scenePath);

  const nlohmann::json data = viewPageData(*scene, plans, opt.plans, opt.logs, opt.title, opt.maxBoxes);
  const std::string html = viewPageHtml(data);
  writeFileAtomically(opt.out, html);
  std::cerr << "view: " << plans.size() << " plan(s), " << opt.logs.size() << " log(s), "
            << data["scene"]["map"]["box_count"] << " boxes from " << data["scene"]["map"]["occupied_leaves"]
            << " occupied leaves -> " << opt.out << " (" << html.size() / 1024 << " KiB)\n";
  return 0;
}

CommandRegistrar reg({"", "view",
                      "Write a self-contained HTML page showing plans, their scene and tracking logs",
                      [](CLI::App& cmd) {
                        auto opt = std::make_shared<ViewOptions>();
                        cmd.add_option("plans", opt->plans, "Plan JSON files (from `morphplan plan`)");
                        cmd.add_option("--scene", opt->scene,
                                       "Scene YAML or .bt/.ot map (default: the plans' scene)");
                        cmd.add_option("--log", opt->logs, "Tracking CSV from `morphplan track` (repeatable)")
                            ->allow_extra_args(false);
                        cmd.add_option("--out", opt->out, "Output HTML file")->required();
                        cmd.add_option("--title", opt->title, "Page title");
                        cmd.add_option("--fly", opt->fly,
                                       "A `morphplan fly` output folder (with --scene): committed "
                                       "trajectories, the flight, events and revealed voxels");
                        cmd.add_option("--max-boxes", opt->maxBoxes,
                                       "Most map boxes to draw; the map is coarsened until it fits")
                            ->check(CLI::Range(100, 2000000));
                        return std::function<int()>([opt] { return runView(*opt); });
                      }});

}  // namespace
}  // namespace morphplan::app
