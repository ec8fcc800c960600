// `morphplan bench collision`: sampled-point clearance vs the exact FCL check (CSV + markdown).
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/command.h"
#include "app/commands/bench_output.h"
#include "bench/bench_plots.h"
#include "bench/collision_bench.h"
#include "core/errors.h"
#include "core/robot_model.h"

namespace morphplan::app {
namespace {

struct BenchArgs {
  std::string payload = "none";
  std::string payloadOffset;
  std::string scene;
  std::vector<int> nTheta{8, 16, 32};
  std::vector<int> nL{1, 2, 4};
  int samples = 2000;
  std::uint64_t seed = 1;
  double margin = 0.05;
  std::string out;
  std::string shard = "1/1";
};

int run(const BenchArgs& args) {
  CollisionBenchOptions options;
  options.scenePath = args.scene;
  options.nTheta = args.nTheta;
  options.nL = args.nL;
  options.samples = args.samples;
  options.seed = args.seed;
  if (!(args.margin >= 0.0)) throw InputError("--margin", "must be >= 0");
  options.margin = args.margin;
  if (args.payload != "none") {
    Payload payload;
    payload.shape = parsePayloadShape(args.payload, "--payload");
    if (!args.payloadOffset.empty()) payload.offset = parseVector3(args.payloadOffset, "--payload-offset");
    options.payload = payload;
  } else if (!args.payloadOffset.empty()) {
    throw InputError("--payload-offset", "needs --payload box|cylinder");
  }
  const auto robot = RobotModel::loadDefault();
  options.rMin = robot->minRadius();
  options.rMax = robot->maxRadius();
  options.height = robot->height();
  options.shard = parseShard(args.shard);
  makeOutputDir(args.out);
  const CollisionBenchResult result = runCollisionBench(options, std::cerr);
  const std::vector<BenchFile> files = collisionBenchOutputs(result, options);
  writeBenchFiles(args.out, files);
  std::cout << benchFile(files, "collision.md");
  writeBenchFigures(args.out, std::cerr);
  return 0;
}

CommandRegistrar reg(
    {"bench", "collision", "Sampled-point clearance model vs the exact FCL check", [](CLI::App& cmd) {
       auto args = std::make_shared<BenchArgs>();
       cmd.add_option("--payload", args->payload, "Payload in the body model: box, cylinder or none")
           ->capture_default_str();
       cmd.add_option("--payload-offset", args->payloadOffset, "Payload centre in the body frame x,y,z (m)");
       cmd.add_option("--scene", args->scene, "Scene YAML or .bt/.ot map (default: generated narrow_gaps)");
       cmd.add_option("--n-theta", args->nTheta, "Angular resolutions N_theta (list)")
           ->delimiter(',')
           ->capture_default_str();
       cmd.add_option("--n-l", args->nL, "Axial resolutions N_l (list)")
           ->delimiter(',')
           ->capture_default_str();
       cmd.add_option("--samples", args->samples, "Random states near obstacles")->capture_default_str();
       cmd.add_option("--seed", args->seed, "Seed of the states and of the generated scene")
           ->capture_default_str();
       cmd.add_option("--margin", args->margin, "D_margin for the '< margin' columns (m)")
           ->capture_default_str();
       cmd.add_option("--out", args->out, "Output directory (collision.csv, collision.md)")->required();
       addShardOption(cmd, args->shard);
       return std::function<int()>([args] { return run(*args); });
     }});

}  // namespace
}  // namespace morphplan::app
