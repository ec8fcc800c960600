#include "bench/bench_plots.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <vector>

#include "core/robot_model.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/closed_loop.h"
#include "pipeline/track_csv.h"

extern char** environ;

namespace morphplan {
namespace {

namespace fs = std::filesystem;

// Runs argv[0] with the arguments, its stdout sent to stderr (the bench's stdout carries its
// table) or, with `quiet`, both to /dev/null. Returns the exit code, -1 when it cannot start.
int spawnWait(const std::vector<std::string>& args, bool quiet) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  } else {
    posix_spawn_file_actions_adddup2(&actions, 2, 1);
  }
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::string plotsScriptPath() {
#ifdef MORPHPLAN_SOURCE_DIR
  const fs::path src = fs::path(MORPHPLAN_SOURCE_DIR) / "python" / "morphplan" / "plots.py";
  if (fs::is_regular_file(src)) return src.string();
#endif
#ifdef MORPHPLAN_INSTALL_DATADIR
  return (fs::path(MORPHPLAN_INSTALL_DATADIR).parent_path() / "plots.py").string();
#else
  return "python/morphplan/plots.py";
#endif
}

std::string plottingPython(std::string& why) {
  const char* env = std::getenv("MORPHPLAN_PYTHON");
  const std::string python = env && *env ? env : "/usr/bin/python3";
  if (access(python.c_str(), X_OK) != 0) {
    why = python + " not found";
    return "";
  }
  if (spawnWait({python, "-c", "import matplotlib"}, true) != 0) {
    why = python + " cannot import matplotlib (Debian: apt-get install python3-matplotlib)";
    return "";
  }
  return python;
}

int runPlots(const std::string& dir, std::ostream& log) {
  std::string why;
  const std::string python = plottingPython(why);
  if (python.empty()) {
    log << "figures skipped: " << why << "\n";
    return -1;
  }
  const std::string script = plotsScriptPath();
  if (!fs::is_regular_file(script)) {
    log << "figures skipped: " << script << " not found\n";
    return -1;
  }
  log.flush();
  return spawnWait({python, script, dir}, false);
}

void writeBenchFigures(const std::string& dir, std::ostream& log) {
  const int rc = runPlots(dir, log);
  if (rc > 0) log << "figures: the plotting script failed (exit " << rc << ")\n";
}

void writeFigure8Figures(const Figure8Options& options, const std::string& dir, std::ostream& log) {
  try {
    const RobotModelPtr robot = RobotModel::loadDefault();
    const PluginRegistry registry = makeBuiltinRegistry();
    const double speed = *std::max_element(options.speeds.begin(), options.speeds.end());
    // The bench's own reference and loop settings, so the tracks are the runs it measured.
    const PiecewiseTrajectory ref =
        makeFigureEight(speed, options.laps + 1, robot->minRadius(), robot->maxRadius(), options.amplitude);
    std::string csv;
    for (const std::string& name : options.controllers) {
      ControllerPtr controller = registry.makeController(name, Params("controller " + name));
      ClosedLoopOptions loop;
      loop.seed = options.seed;
      loop.duration = ref.duration() / (options.laps + 1) * options.laps;
      const std::string one =
          trackCsv(runClosedLoop(robot, *controller, ref, options.disturbances, loop), name);
      csv += csv.empty() ? one : one.substr(one.find('\n') + 1);  // one header
    }
    const fs::path path = fs::path(dir) / "figure8_tracks.csv";
    const std::string tmp = path.string() + ".tmp";
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      out << csv;
      if (!out) throw std::runtime_error("cannot write " + path.string());
    }
    fs::rename(tmp, path);
    log << "figure8: tracks at " << speed << " m/s in " << path.string() << "\n";
  } catch (const std::exception& e) {
    log << "figure8: tracks not written: " << e.what() << "\n";
  }
  writeBenchFigures(dir, log);
}

}  // namespace morphplan
