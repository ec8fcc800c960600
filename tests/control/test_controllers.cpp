// Controllers in closed loop: force estimate, INDI against a torque step, tracking bounds,
// parameter validation.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "bench/figure8_bench.h"
#include "core/errors.h"
#include "core/robot_model.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/closed_loop.h"
#include "plugins/controllers/low_pass_filter.h"

using namespace morphplan;

namespace {

PiecewiseTrajectory hover(const Eigen::Vector3d& p, double r, double duration) {
  TrajectoryPiece piece;
  piece.duration = duration;
  piece.coefficients.row(0) << p.transpose(), r;
  return PiecewiseTrajectory({piece});
}

const PluginRegistry& registry() {
  static const PluginRegistry r = makeBuiltinRegistry();
  return r;
}

ControllerPtr make(const std::string& name, const std::string& yaml = "{}") {
  return registry().makeController(name, Params(YAML::Load(yaml), name));
}

double attitudeError(const TrackRow& row) {
  return row.q.angularDistance(row.qRef);
}

/** Last time in [from, to] at which the attitude error exceeded `band` (to when never settled). */
double settlingTime(const ClosedLoopResult& r, double from, double band) {
  double last = from;
  for (const TrackRow& row : r.rows) {
    if (row.t >= from && attitudeError(row) > band) last = row.t;
  }
  return last - from;
}

}  // namespace

TEST(LowPassFilter, PassesDcAndAttenuatesAboveCutoff) {
  LowPassFilter<1> f(10.0, 100.0);
  Eigen::Matrix<double, 1, 1> x;
  double peak = 0.0;
  for (int k = 0; k < 400; ++k) {
    x(0) = 1.0 + std::sin(2 * M_PI * 40.0 * k / 100.0);
    const double y = f.update(x)(0);
    if (k > 200) peak = std::max(peak, std::abs(y - 1.0));
  }
  EXPECT_LT(peak, 0.1);  // -2nd-order Butterworth: |H(40 Hz)| about 0.06
  EXPECT_THROW(butterworthLowPass(60.0, 100.0), InputError);
}

TEST(EnhancedController, ForceEstimateConvergesToConstantExternalForce) {
  const RobotModelPtr robot = RobotModel::loadDefault();
  DisturbanceSettings d;
  d.windEnabled = true;
  d.windMeanForce = Eigen::Vector3d(0.6, -0.4, 0.5);
  ControllerPtr c = make("nmpc_enhanced");
  const ClosedLoopResult r = runClosedLoop(robot, *c, hover({0, 0, 1}, 0.15, 4.0), d, ClosedLoopOptions{});
  ASSERT_FALSE(r.diverged) << r.divergence;
  EXPECT_LT((c->externalForceEstimate() - d.windMeanForce).norm(), 0.01)
      << c->externalForceEstimate().transpose();
  // And the compensated controller holds position under it, the baseline does not.
  ControllerPtr base = make("nmpc");
  const ClosedLoopResult rb =
      runClosedLoop(robot, *base, hover({0, 0, 1}, 0.15, 4.0), d, ClosedLoopOptions{});
  const double errEnhanced = (r.rows.back().p - r.rows.back().pRef).norm();
  const double errBase = (rb.rows.back().p - rb.rows.back().pRef).norm();
  EXPECT_LT(errEnhanced, 0.2 * errBase) << errEnhanced << " vs " << errBase;
  EXPECT_EQ(base->externalForceEstimate(), Eigen::Vector3d::Zero());
}

TEST(EnhancedController, IndiRejectsStepTorqueFasterThanBaseline) {
  const RobotModelPtr robot = RobotModel::loadDefault();
  DisturbanceSettings d;
  d.torqueEnabled = true;
  d.externalTorque = Eigen::Vector3d(0.1, 0.0, 0.0);
  d.torqueStart = 1.0;
  const PiecewiseTrajectory ref = hover({0, 0, 1}, robot->maxRadius(), 4.0);
  ControllerPtr base = make("nmpc");
  ControllerPtr indi = make("nmpc_enhanced", "{force_compensation: false}");
  const ClosedLoopResult rb = runClosedLoop(robot, *base, ref, d, ClosedLoopOptions{});
  const ClosedLoopResult ri = runClosedLoop(robot, *indi, ref, d, ClosedLoopOptions{});
  ASSERT_FALSE(rb.diverged || ri.diverged);
  const double band = 0.002;  // rad
  const double tBase = settlingTime(rb, 1.0, band), tIndi = settlingTime(ri, 1.0, band);
  double peakBase = 0.0, peakIndi = 0.0;
  for (const auto& row : rb.rows) peakBase = std::max(peakBase, attitudeError(row));
  for (const auto& row : ri.rows) peakIndi = std::max(peakIndi, attitudeError(row));
  RecordProperty("settling_base_s", std::to_string(tBase));
  RecordProperty("settling_indi_s", std::to_string(tIndi));
  EXPECT_LT(tIndi, 1.0) << "indi " << tIndi << " s, baseline " << tBase << " s, peaks " << peakIndi << " "
                        << peakBase;
  if (std::getenv("MORPHPLAN_VERBOSE"))
    std::printf("settling indi %g s baseline %g s, peak %g vs %g rad\n", tIndi, tBase, peakIndi, peakBase);
  EXPECT_LT(tIndi, 0.6 * tBase) << "indi " << tIndi << " s, baseline " << tBase << " s";
  EXPECT_LT(peakIndi, 0.5 * peakBase);
}

TEST(Controllers, EachTracksAGentleMorphingFigureEightUnderDisturbances) {
  const RobotModelPtr robot = RobotModel::loadDefault();
  const DisturbanceSettings d =
      loadDisturbances(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/disturbances/realistic.yaml");
  const PiecewiseTrajectory ref = makeFigureEight(0.8, 2, robot->minRadius(), robot->maxRadius(), 1.0);
  ClosedLoopOptions o;
  o.duration = 0.5 * ref.duration();
  std::map<std::string, double> rmse;
  for (const std::string& name : registry().controllerNames()) {
    ControllerPtr c = make(name);
    const ClosedLoopResult r = runClosedLoop(robot, *c, ref, d, o);
    EXPECT_FALSE(r.diverged) << name << ": " << r.divergence;
    EXPECT_LT(r.maxError, 0.15) << name;
    EXPECT_GT(r.rows.size(), 100u);
    // The servo follows the morphing reference within its first-order lag.
    double radiusError = 0.0;
    for (const auto& row : r.rows) radiusError = std::max(radiusError, std::abs(row.r - row.rRef));
    EXPECT_LT(radiusError, 0.01) << name;
    rmse[name] = r.rmse;
  }
  EXPECT_LT(rmse["nmpc_enhanced"], rmse["nmpc"]);
}

TEST(Controllers, BadParametersAreInputErrors) {
  const auto expectError = [](const std::string& name, const std::string& yaml, const std::string& word) {
    try {
      make(name, yaml);
      ADD_FAILURE() << name << " accepted " << yaml;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  expectError("nmpc", "{q_p: -1}", "q_p");
  expectError("nmpc", "{horizon: 0}", "horizon");
  expectError("nmpc", "{r: 0}", "r");
  expectError("nmpc", "{q_pp: 200}", "q_pp");
  expectError("nmpc", "{step_s: -0.05}", "step_s");
  expectError("nmpc_enhanced", "{angular_cutoff_hz: 70}", "angular_cutoff_hz");
  expectError("nmpc_enhanced", "{indi: maybe}", "indi");
  expectError("geometric", "{attitude_gain: -3}", "attitude_gain");
  expectError("geometric", "{horizon: 20}", "horizon");
  EXPECT_NO_THROW(make("nmpc", "{horizon: 10, step_s: 0.1, q_p: 100}"));
}

// Every file in configs/controllers/ is the parameter file of the registered controller it is
// named after, and that controller accepts it.
TEST(Controllers, ShippedParameterFilesAreAccepted) {
  const std::vector<std::string> names = registry().controllerNames();
  int files = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/controllers")) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const std::string name = entry.path().stem().string(), path = entry.path().string();
    ASSERT_NE(std::find(names.begin(), names.end(), name), names.end())
        << path << " names no registered controller";
    EXPECT_NO_THROW(registry().makeController(name, Params(loadYamlFile(path), path))) << name;
  }
  EXPECT_GT(files, 0);
}

TEST(Controllers, RegisteredWithDescriptions) {
  ASSERT_FALSE(registry().controllerNames().empty());
  for (const std::string& name : registry().controllerNames()) {
    EXPECT_FALSE(registry().describe(name).empty()) << name;
    EXPECT_NEAR(make(name)->period(), 0.01, 1e-12) << name;
  }
}
