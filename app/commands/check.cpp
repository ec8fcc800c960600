// `morphplan check`: full-shape clearance from the distance field and the exact FCL verdict
// for one body pose. Exit 0 free, 1 in collision (FCL), 2 bad input.
#include <cstdio>
#include <memory>

#include "app/command.h"
#include "core/robot_model.h"
#include "core/scene.h"
#include "pipeline/pose_check.h"

namespace morphplan::app {
namespace {

struct CheckArgs {
  std::string scene, position;
  double radius = 0.0;
  bool payload = false;
  double roll = 0.0, pitch = 0.0, yaw = 0.0;
  BodySampling sampling;
};

int run(const CheckArgs& args) {
  PoseQuery query;
  query.position = parseVector3(args.position, "--position");
  query.radius = args.radius;
  query.payload = args.payload;
  query.rollDeg = args.roll;
  query.pitchDeg = args.pitch;
  query.yawDeg = args.yaw;
  query.sampling = args.sampling;
  const auto robot = RobotModel::loadDefault();
  validatePoseQuery(query, *robot);  // before the (slow) map load
  const ScenePtr scene = loadScene(args.scene);
  const PoseCheckResult c = checkPose(*scene, *robot, query);
  std::printf("clearance_m %.4f\n", c.clearance);
  std::printf("sample_points %zu\n", c.samplePoints);
  std::printf("payload %s\n", c.payload ? "yes" : "no");
  std::printf("inside_bounds %s\n", c.insideBounds ? "yes" : "no");
  std::printf("fcl_collision %s\n", c.collision ? "yes" : "no");
  std::printf("verdict %s\n", c.collision ? "collision" : "free");
  return c.collision ? 1 : 0;
}

CommandRegistrar reg(
    {"", "check", "Full-shape clearance and the exact (FCL) collision verdict of one pose",
     [](CLI::App& cmd) {
       auto args = std::make_shared<CheckArgs>();
       cmd.add_option("--scene", args->scene, "Scene YAML or .bt/.ot map")->required();
       cmd.add_option("--position", args->position, "Body origin x,y,z (m)")->required();
       cmd.add_option("--radius", args->radius, "Ring radius r (m), within the robot's limits")->required();
       cmd.add_flag("--payload", args->payload,
                    "Include the payload (the scene's, else the default 0.2 x 0.2 x 0.4 m box)");
       cmd.add_option("--roll", args->roll, "Roll (deg)");
       cmd.add_option("--pitch", args->pitch, "Pitch (deg)");
       cmd.add_option("--yaw", args->yaw, "Yaw (deg); R = Rz(yaw) Ry(pitch) Rx(roll)");
       cmd.add_option("--n-theta", args->sampling.nTheta, "Sample points per ring N_theta")
           ->capture_default_str();
       cmd.add_option("--n-l", args->sampling.nL, "Axial intervals N_l")->capture_default_str();
       cmd.add_option("--cap-rings", args->sampling.capRings,
                      "Sample rings on each flat face (0: side only, as the planners)")
           ->capture_default_str();
       return std::function<int()>([args] { return run(*args); });
     }});

}  // namespace
}  // namespace morphplan::app
