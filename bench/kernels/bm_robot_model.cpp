// Cost of the robot model and flatness queries that controllers and optimizers call per step.
#include <benchmark/benchmark.h>

#include "core/flatness.h"
#include "core/plan_record.h"
#include "core/robot_model.h"

namespace {

void BM_MassProperties(benchmark::State& state) {
  const auto robot = morphplan::RobotModel::loadDefault();
  double r = 0.131;
  for (auto _ : state) {
    benchmark::DoNotOptimize(robot->massProperties(r));
    r = r > 0.21 ? 0.131 : r + 1e-4;
  }
}
BENCHMARK(BM_MassProperties);

void BM_MassPropertiesWithPayload(benchmark::State& state) {
  const auto robot = morphplan::RobotModel::loadDefault();
  const morphplan::Payload payload;
  for (auto _ : state) benchmark::DoNotOptimize(robot->massProperties(0.17, &payload));
}
BENCHMARK(BM_MassPropertiesWithPayload);

void BM_Allocation(benchmark::State& state) {
  const auto robot = morphplan::RobotModel::loadDefault();
  for (auto _ : state) benchmark::DoNotOptimize(robot->allocation(0.17));
}
BENCHMARK(BM_Allocation);

void BM_LoadRobot(benchmark::State& state) {
  const std::string dir = std::string(MORPHPLAN_SOURCE_DIR) + "/configs/robots/";
  for (auto _ : state)
    benchmark::DoNotOptimize(morphplan::RobotModel::load(dir + "rr.urdf", dir + "rr.yaml"));
}
BENCHMARK(BM_LoadRobot)->Unit(benchmark::kMicrosecond);

void BM_AttitudeAndRates(benchmark::State& state) {
  Eigen::Vector3d a(1.0, -0.5, 0.3);
  const Eigen::Vector3d j(0.2, 0.1, -0.4);
  for (auto _ : state) {
    benchmark::DoNotOptimize(morphplan::attitudeFromAcceleration(a, 0.2));
    benchmark::DoNotOptimize(morphplan::bodyRatesFromJerk(a, j, 0.2));
    a.x() += 1e-9;
  }
}
BENCHMARK(BM_AttitudeAndRates);

void BM_AttitudeGradient(benchmark::State& state) {
  const Eigen::Vector3d a(1.0, -0.5, 0.3);
  const Eigen::Matrix3d g = Eigen::Matrix3d::Ones();
  for (auto _ : state) benchmark::DoNotOptimize(morphplan::attitudeGradientToAcceleration(a, 0.2, g));
}
BENCHMARK(BM_AttitudeGradient);

void BM_PlanToJson20s(benchmark::State& state) {
  morphplan::PlanRecord plan;
  std::vector<morphplan::TrajectoryPiece> pieces(20);
  for (auto& p : pieces) {
    p.duration = 1.0;
    p.coefficients.setRandom();
  }
  plan.trajectory = morphplan::PiecewiseTrajectory(pieces);
  for (auto _ : state) benchmark::DoNotOptimize(morphplan::toJson(plan).dump());
}
BENCHMARK(BM_PlanToJson20s)->Unit(benchmark::kMillisecond);

}  // namespace
