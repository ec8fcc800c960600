// The controller grid: every registered controller x {hover, a position step with a radius step,
// a slice of the morphing figure-eight} x every disturbance file in configs/disturbances/ (a
// directory listing) in closed loop on the simulator (runClosedLoop). Each case must stay stable
// and within the error bounds of controller_bounds.yaml beside this file: the bounds belong to
// the reference and the disturbance, not to a controller, so a newly registered controller (or a
// new disturbance file, under the reference's `default`) is held to them with no new test code.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "bench/figure8_bench.h"
#include "pipeline/closed_loop.h"
#include "sim/disturbances.h"
#include "tests/factory/files.h"
#include "tests/factory/presets.h"
#include "tests/grid/grid_combinations.h"

namespace morphplan::test {
namespace {

/** The references, by name (the keys of controller_bounds.yaml). */
const std::vector<std::string>& referenceNames() {
  static const std::vector<std::string> names{"hover", "step", "figure8_slice"};
  return names;
}

/** Seconds simulated per reference: past the grasp at 2 s of grasp.yaml and the torque step at
 *  1 s of torque_step.yaml, with time to settle after them. */
constexpr double kRunSeconds = 5.0;
/** The final stretch whose error measures where the controller settles, s. */
constexpr double kFinalSeconds = 1.0;

PiecewiseTrajectory constantPiece(const Eigen::Vector3d& p, double r, double duration) {
  TrajectoryPiece piece;
  piece.duration = duration;
  piece.coefficients.row(0) << p.transpose(), r;
  return PiecewiseTrajectory({piece});
}

PiecewiseTrajectory makeReference(const std::string& name) {
  const RobotModelPtr robot = testRobot();
  const Eigen::Vector3d p0(0.0, 0.0, 1.0);
  if (name == "hover") return constantPiece(p0, robot->maxRadius(), kRunSeconds);
  if (name == "step") {
    // At t = 1 s the set point jumps 0.3 m sideways and 0.1 m up, the radius from r_max to r_min.
    TrajectoryPiece before = constantPiece(p0, robot->maxRadius(), 1.0).pieces()[0];
    TrajectoryPiece after =
        constantPiece(p0 + Eigen::Vector3d(0.3, 0.0, 0.1), robot->minRadius(), kRunSeconds - 1.0).pieces()[0];
    return PiecewiseTrajectory({before, after});
  }
  // Two laps at 1 m/s peak speed (more than the run needs, so the NMPC horizon never sees an end).
  return makeFigureEight(1.0, 2, robot->minRadius(), robot->maxRadius(), 1.0);
}

/** Every *.yaml in configs/disturbances/, sorted by file stem. */
std::vector<std::string> disturbanceNames() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(sourcePath("configs/disturbances")))
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

struct ControllerCase {
  std::string controller, reference, disturbance;
  std::string name() const { return controller + "__" + reference + "__" + disturbance; }
};

void PrintTo(const ControllerCase& c, std::ostream* os) {
  *os << c.name();
}

std::vector<ControllerCase> registeredCases() {
  std::vector<ControllerCase> out;
  for (const std::string& controller : gridRegistry().controllerNames())
    for (const std::string& reference : referenceNames())
      for (const std::string& disturbance : disturbanceNames())
        out.push_back({controller, reference, disturbance});
  return out;
}

const YAML::Node& bounds() {
  static const YAML::Node node = YAML::LoadFile(gridFile("controller_bounds.yaml"));
  return node;
}

/** The bounds of a case: its disturbance's entry under the reference, else the reference's default. */
YAML::Node boundsFor(const ControllerCase& c) {
  const YAML::Node ref = bounds()[c.reference];
  if (ref[c.disturbance]) return ref[c.disturbance];
  return ref["default"];
}

class ControllerGrid : public ::testing::TestWithParam<ControllerCase> {};

TEST_P(ControllerGrid, StableAndWithinTheErrorBound) {
  const ControllerCase& c = GetParam();
  const YAML::Node b = boundsFor(c);
  ASSERT_TRUE(b && b["max_error_m"] && b["final_error_m"])
      << "controller_bounds.yaml has neither " << c.reference << "." << c.disturbance << " nor "
      << c.reference << ".default";
  const DisturbanceSettings d =
      loadDisturbances(sourcePath("configs/disturbances/" + c.disturbance + ".yaml"));
  ControllerPtr controller =
      gridRegistry().makeController(c.controller, Params("controller " + c.controller));
  ClosedLoopOptions options;
  options.duration = kRunSeconds;
  const ClosedLoopResult r = runClosedLoop(testRobot(), *controller, makeReference(c.reference), d, options);
  ASSERT_FALSE(r.diverged) << c.name() << ": " << r.divergence;
  ASSERT_GT(r.simulatedSeconds, kRunSeconds - 0.05) << c.name() << ": the run stopped early";
  double finalError = 0.0;
  for (const TrackRow& row : r.rows)
    if (row.t >= kRunSeconds - kFinalSeconds) finalError = std::max(finalError, (row.p - row.pRef).norm());
  RecordProperty("max_error_m", std::to_string(r.maxError));
  RecordProperty("final_error_m", std::to_string(finalError));
  std::printf("[ control  ] %-44s max %.4f m, final %.4f m, rmse %.4f m\n", c.name().c_str(), r.maxError,
              finalError, r.rmse);
  EXPECT_LE(r.maxError, b["max_error_m"].as<double>()) << c.name();
  EXPECT_LE(finalError, b["final_error_m"].as<double>()) << c.name();
}

INSTANTIATE_TEST_SUITE_P(Registered, ControllerGrid, ::testing::ValuesIn(registeredCases()),
                         [](const ::testing::TestParamInfo<ControllerCase>& param_info) {
                           return param_info.param.name();
                         });

// Every entry of the bounds file names a reference of this test and a disturbance file that exists
// (or `default`), and every reference has a default for new disturbance files.
TEST(ControllerGridBounds, NameExistingReferencesAndDisturbances) {
  const std::vector<std::string> files = disturbanceNames();
  std::set<std::string> known(files.begin(), files.end());
  known.insert("default");
  for (const std::string& reference : referenceNames())
    EXPECT_TRUE(bounds()[reference] && bounds()[reference]["default"]) << reference << ": no default bounds";
  for (const auto& ref : bounds()) {
    const std::string name = ref.first.as<std::string>();
    EXPECT_NE(std::find(referenceNames().begin(), referenceNames().end(), name), referenceNames().end())
        << "controller_bounds.yaml: unknown reference " << name;
    for (const auto& entry : ref.second)
      EXPECT_TRUE(known.count(entry.first.as<std::string>()))
          << "controller_bounds.yaml: " << name << "." << entry.first.as<std::string>()
          << " names no file in configs/disturbances/";
  }
}

}  // namespace
}  // namespace morphplan::test
