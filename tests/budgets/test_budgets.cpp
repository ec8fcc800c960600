// The budget mechanism: every registered front-end and optimizer, given a tiny budget on a
// problem it cannot finish in time, returns within 2x the budget plus a constant for process
// noise (the machine is shared), with a failure status or its best result so far. This checks
// that budgets are honoured at all, not how fast anything is.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/errors.h"
#include "core/robot_model.h"
#include "core/scene.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/planning_query.h"
#include "plugins/api/controller.h"
#include "plugins/api/frontend.h"
#include "plugins/api/optimizer.h"
#include "plugins/controllers/nmpc_controller.h"
#include "plugins/controllers/nmpc_solver.h"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// Scheduling noise on a loaded 2-core machine, plus returning and cleaning up, s.
constexpr double kNoiseS = 0.5;

/** A 24 x 8 x 3 m field of pillars; the goal sits in a closed box (unreachable) or in the open. */
std::string clutteredScene(bool enclosedGoal) {
  std::ostringstream s;
  s << "name: budget_clutter\nmap:\n  resolution: 0.1\n  primitives:\n";
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 4; ++j) {
      const double x = 3.0 + 2.0 * i + (j % 2) * 0.9, y = 1.0 + 2.0 * j;
      s << "    - {type: cylinder, centre: [" << x << ", " << y << ", 1.5], radius: 0.35, height: 3.0}\n";
    }
  if (enclosedGoal) {
    s << "    - {type: box, centre: [22.5, 4.0, 0.5], size: [1.6, 1.6, 0.2]}\n"
         "    - {type: box, centre: [22.5, 4.0, 2.5], size: [1.6, 1.6, 0.2]}\n"
         "    - {type: box, centre: [21.8, 4.0, 1.5], size: [0.2, 1.6, 2.2]}\n"
         "    - {type: box, centre: [23.2, 4.0, 1.5], size: [0.2, 1.6, 2.2]}\n"
         "    - {type: box, centre: [22.5, 3.3, 1.5], size: [1.6, 0.2, 2.2]}\n"
         "    - {type: box, centre: [22.5, 4.7, 1.5], size: [1.6, 0.2, 2.2]}\n";
  }
  s << "bounds: {min: [0, 0, 0], max: [24, 8, 3]}\n"
       "start: {position: [1.0, 4.0, 1.5]}\n"
       "goal: {position: [22.5, 4.0, 1.5]}\n";
  return s.str();
}

morphplan::PlanningProblem makeProblem(const std::string& name, bool enclosedGoal) {
  // One folder per test process: ctest -j runs each parametrised case in its own process, and a
  // shared scene.yaml was read by one case while another truncated it (the 0.03 s failure of
  // UnreachableGoalReturnsWithinBudget/ompl_informed_rrtstar).
  const fs::path dir = fs::path(MORPHPLAN_BINARY_DIR) / "test_scratch" /
                       ("budgets_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path scenePath = dir / "scene.yaml";
  std::ofstream(scenePath) << clutteredScene(enclosedGoal);
  const auto scene = morphplan::loadScene(scenePath.string());
  const auto robot = morphplan::RobotModel::loadDefault();
  const auto pipeline =
      morphplan::loadPipeline(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/pipelines/default.yaml");
  return morphplan::makePlanningProblem(scene, robot, pipeline);
}

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

class FrontEndBudget : public ::testing::TestWithParam<std::string> {};

TEST_P(FrontEndBudget, UnreachableGoalReturnsWithinBudget) {
  static const morphplan::PlanningProblem base = makeProblem("frontends", true);
  morphplan::PlanningProblem problem = base;
  problem.timeBudgetS = 0.3;
  const auto registry = morphplan::makeBuiltinRegistry();
  // The PRM family stops on a work limit (roadmap_samples) before its clock; with a limit it cannot
  // reach, the time budget is what must stop it.
  YAML::Node params(YAML::NodeType::Map);
  if (GetParam() == "ompl_prmstar" || GetParam() == "ompl_lazyprmstar") params["roadmap_samples"] = 100000000;
  morphplan::FrontEndPtr frontEnd =
      registry.makeFrontEnd(GetParam(), morphplan::Params(params, "frontend.params"));
  const auto t0 = Clock::now();
  const morphplan::FrontEndResult result = frontEnd->plan(problem);
  const double elapsed = secondsSince(t0);
  std::cout << "[ budget   ] " << GetParam() << ": " << elapsed << " s on " << problem.timeBudgetS
            << " s, status " << morphplan::toString(result.status) << "\n";
  EXPECT_FALSE(result.success()) << GetParam() << " found a path to an enclosed goal";
  EXPECT_LE(elapsed, 2.0 * problem.timeBudgetS + kNoiseS)
      << GetParam() << " took " << elapsed << " s on a " << problem.timeBudgetS << " s budget (status "
      << morphplan::toString(result.status) << ")";
}

std::vector<std::string> frontEnds() {
  return morphplan::makeBuiltinRegistry().frontEndNames();
}

INSTANTIATE_TEST_SUITE_P(Registered, FrontEndBudget, ::testing::ValuesIn(frontEnds()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param;
                         });

class OptimizerBudget : public ::testing::TestWithParam<std::string> {};

TEST_P(OptimizerBudget, LongClutteredPathReturnsWithinBudget) {
  morphplan::PlanningProblem problem = makeProblem("optimizer", false);
  const auto registry = morphplan::makeBuiltinRegistry();
  problem.timeBudgetS = 10.0;
  const morphplan::FrontEndResult path =
      registry.makeFrontEnd("kinodynamic_astar", morphplan::Params("frontend.params"))->plan(problem);
  ASSERT_TRUE(path.success()) << "front-end found no warm start: " << path.message;
  // A 22 m path through 36 pillars: far more than a few milliseconds of L-BFGS work.
  problem.timeBudgetS = 0.005;
  morphplan::TrajectoryOptimizerPtr optimizer =
      registry.makeOptimizer(GetParam(), morphplan::Params("optimizer.params"));
  const auto t0 = Clock::now();
  const morphplan::OptimizerResult result = optimizer->optimize(problem, path);
  const double elapsed = secondsSince(t0);
  std::cout << "[ budget   ] " << GetParam() << ": " << elapsed << " s on " << problem.timeBudgetS
            << " s, status " << morphplan::toString(result.status) << ", " << result.iterations
            << " iterations\n";
  EXPECT_LE(elapsed, 2.0 * problem.timeBudgetS + kNoiseS)
      << GetParam() << " took " << elapsed << " s on a " << problem.timeBudgetS << " s budget (status "
      << morphplan::toString(result.status) << ", " << result.iterations << " iterations)";
  // Whatever it returns must be usable: a failure status, or a trajectory with finite pieces.
  if (result.status == morphplan::PlanStatus::Success) {
    ASSERT_GT(result.trajectory.pieces().size(), 0u);
    EXPECT_TRUE(std::isfinite(result.trajectory.duration()));
  }
}

std::vector<std::string> optimizers() {
  return morphplan::makeBuiltinRegistry().optimizerNames();
}

INSTANTIATE_TEST_SUITE_P(Registered, OptimizerBudget, ::testing::ValuesIn(optimizers()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param;
                         });

// The NMPC bounds its work per control step by `time_budget_s`. Hard problem: a 200-stage horizon,
// 300 cold-start iterations at tolerance 1e-9, from 10 m off the reference, upside down and spinning; with no
// budget the same step takes far longer than the budget (checked first, so the test would catch a budget that
// is never reached), and with it the step returns `timeout` within 2x the budget.
morphplan::PiecewiseTrajectory nmpcReference() {
  morphplan::TrajectoryPiece piece;
  piece.duration = 5.0;
  piece.coefficients.setZero();
  piece.coefficients.row(0) << 0.0, 0.0, 1.0, 0.2;
  piece.coefficients.row(1) << 1.0, 0.0, 0.0, 0.0;
  return morphplan::PiecewiseTrajectory({piece});
}

std::unique_ptr<morphplan::NmpcController> makeNmpc(double budget) {
  YAML::Node params(YAML::NodeType::Map);
  params["time_budget_s"] = budget;
  params["horizon"] = 200;
  params["initial_iterations"] = 300;
  params["iterations_per_step"] = 100;
  morphplan::ControllerPtr c =
      morphplan::makeBuiltinRegistry().makeController("nmpc", morphplan::Params(params, "controller.params"));
  auto* nmpc = dynamic_cast<morphplan::NmpcController*>(c.get());
  if (!nmpc) return nullptr;
  c.release();
  auto out = std::unique_ptr<morphplan::NmpcController>(nmpc);
  out->reset(morphplan::RobotModel::loadDefault(), std::nullopt, nmpcReference());
  return out;
}

morphplan::ControllerInput farOffInput(double t) {
  morphplan::ControllerInput input;
  input.t = t;
  // Far from the reference, upside down and spinning: a hard solve for the box-DDP.
  input.state.p = Eigen::Vector3d(8.0, -6.0, 0.0);
  input.state.v = Eigen::Vector3d(-3.0, 2.0, 1.0);
  input.state.q = Eigen::Quaterniond(Eigen::AngleAxisd(3.0, Eigen::Vector3d(1.0, 0.3, 0.0).normalized()));
  input.state.omega = Eigen::Vector3d(4.0, -3.0, 2.0);
  return input;
}

TEST(NmpcBudget, ControlStepHonoursTimeBudget) {
  constexpr double kBudget = 0.05;
  // Unbudgeted, the cold step runs many iterations (it is a hard problem for this budget).
  auto unlimited = makeNmpc(0.0);
  ASSERT_NE(unlimited, nullptr) << "the nmpc controller is not an NmpcController";
  auto t0 = Clock::now();
  unlimited->computeThrusts(farOffInput(0.0));
  const double unlimitedS = secondsSince(t0);
  const morphplan::NmpcSolveStats free = unlimited->core().lastStats();
  std::cout << "[ budget   ] nmpc without a budget: " << unlimitedS << " s, " << free.iterations
            << " iterations, " << morphplan::toString(free.status) << "\n";
  ASSERT_GT(unlimitedS, 2.0 * kBudget)
      << "the problem is not hard enough to test a " << kBudget << " s budget";
  EXPECT_NE(free.status, morphplan::NmpcSolveStatus::Timeout);

  auto nmpc = makeNmpc(kBudget);
  for (int step = 0; step < 3; ++step) {  // the cold start, then two warm steps
    t0 = Clock::now();
    const Eigen::Vector4d thrusts = nmpc->computeThrusts(farOffInput(0.01 * step));
    const double elapsed = secondsSince(t0);
    const morphplan::NmpcSolveStats& stats = nmpc->core().lastStats();
    std::cout << "[ budget   ] nmpc step " << step << ": " << elapsed << " s on " << kBudget << " s, "
              << stats.iterations << " iterations, " << morphplan::toString(stats.status) << "\n";
    EXPECT_EQ(stats.status, morphplan::NmpcSolveStatus::Timeout) << "step " << step;
    EXPECT_TRUE(thrusts.allFinite()) << "the fallback must be a usable command";
    EXPECT_LE(elapsed, 2.0 * kBudget) << "step " << step;
    EXPECT_LE(stats.wallTimeS, 2.0 * kBudget) << "step " << step;
  }
}

TEST(NmpcBudget, BudgetMustBeANonNegativeNumber) {
  const auto registry = morphplan::makeBuiltinRegistry();
  for (const char* bad : {"-0.01", ".nan", "fast"}) {
    try {
      registry.makeController(
          "nmpc",
          morphplan::Params(YAML::Load(std::string("{time_budget_s: ") + bad + "}"), "controller.params"));
      ADD_FAILURE() << "time_budget_s: " << bad << " was accepted";
    } catch (const morphplan::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("time_budget_s"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(registry.makeController(
      "nmpc", morphplan::Params(YAML::Load("{time_budget_s: 0}"), "controller.params")));
  EXPECT_NO_THROW(registry.makeController(
      "nmpc_enhanced", morphplan::Params(YAML::Load("{time_budget_s: 0.005}"), "controller.params")));
}

// The fallback: when the budget runs out before an iteration completes, the solver keeps the
// previous solution shifted, untouched, and says `timeout`.
TEST(NmpcBudget, ExhaustedBudgetKeepsThePreviousSolutionShifted) {
  morphplan::NmpcProblem pr;
  pr.horizon = 40;
  pr.model.mass = 1.6;
  pr.model.update();
  pr.inputMin << 0.6, -0.5, -0.5, -0.1;
  pr.inputMax << 32.0, 0.5, 0.5, 0.1;
  morphplan::NmpcState xr = morphplan::NmpcState::Zero();
  xr.segment<3>(0) = Eigen::Vector3d(0.6, -0.3, 2.0);
  xr(6) = 1.0;
  pr.stateReference.assign(pr.horizon + 1, xr);
  pr.inputReference.assign(pr.horizon, morphplan::NmpcInput(1.6 * 9.81, 0, 0, 0));
  morphplan::NmpcState x0 = morphplan::NmpcState::Zero();
  x0(6) = 1.0;
  morphplan::NmpcSolver solver;
  solver.initialize(pr, x0);
  const morphplan::NmpcSolveStats first = solver.solve(pr, x0, 20, 0.0);
  ASSERT_EQ(first.status, morphplan::NmpcSolveStatus::IterationLimit);
  solver.shift(0.2);
  const std::vector<morphplan::NmpcInput> shifted = solver.inputs();
  const morphplan::NmpcSolveStats timed = solver.solve(pr, x0, 20, 0.0, 1e-9);
  EXPECT_EQ(timed.status, morphplan::NmpcSolveStatus::Timeout);
  EXPECT_FALSE(timed.converged);
  ASSERT_EQ(solver.inputs().size(), shifted.size());
  for (std::size_t i = 0; i < shifted.size(); ++i) EXPECT_EQ(solver.inputs()[i], shifted[i]) << "stage " << i;
  EXPECT_DOUBLE_EQ(timed.cost, pr.cost(x0, shifted));
  // The same call without a budget does improve on it.
  const morphplan::NmpcSolveStats untimed = solver.solve(pr, x0, 20, 0.0);
  EXPECT_EQ(untimed.status, morphplan::NmpcSolveStatus::IterationLimit);
  EXPECT_LT(untimed.cost, timed.cost);
}

}  // namespace
