// Plan JSON: contract keys, exact round trip, and every malformed file an InputError.
#include "core/plan_record.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "core/errors.h"

namespace morphplan {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;

/** A plan with awkward numbers (full 17-digit mantissas, tiny and huge magnitudes). */
PlanRecord makePlan() {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PlanRecord plan;
  plan.status = PlanStatus::Success;
  plan.message = "";
  plan.pipeline = {{"name", "shape_adaptive"},
                   {"frontend", {{"type", "kinodynamic_astar"}, {"max_tau", 0.6}}}};
  plan.seed = 18446744073709551557ull;  // needs all 64 bits
  plan.scenePath = "configs/scenes/narrow_gaps.yaml";
  plan.sceneName = "narrow_gaps";
  plan.boundsMin = Eigen::Vector3d(-1.0, -2.5, 0.0);
  plan.boundsMax = Eigen::Vector3d(10.1, 2.5, 3.0);
  plan.radiusMode = "adaptive";
  plan.payload = Payload{};
  plan.frontend.status = PlanStatus::Success;
  plan.frontend.frontend = "kinodynamic_astar";
  for (int i = 0; i < 4; ++i) {
    Waypoint w;
    w.t = 0.8 * i + 1e-3 * u(rng);
    w.p = Eigen::Vector3d(u(rng), u(rng), 1.0 + u(rng));
    w.r = 0.17 + 0.03 * u(rng);
    w.hasVelocity = i % 2 == 0;
    if (w.hasVelocity) w.v = Eigen::Vector3d(u(rng), u(rng), u(rng)), w.vr = 1e-17 * u(rng);
    plan.frontend.waypoints.push_back(w);
  }
  plan.frontend.stats = {12345, 0.1 / 3.0, 2.0 / 7.0, std::sqrt(2.0)};
  plan.metrics = {
      {"pce", 7.34 + u(rng)}, {"rce", 1e-300}, {"total_cost", 3.2e+250}, {"min_clearance_m", NAN}};
  std::vector<TrajectoryPiece> pieces(3);
  for (TrajectoryPiece& p : pieces) {
    p.duration = 0.5 + std::abs(u(rng));
    for (int k = 0; k < 6; ++k)
      for (int c = 0; c < 4; ++c) p.coefficients(k, c) = u(rng) * std::pow(10.0, k - 3);
  }
  plan.trajectory = PiecewiseTrajectory(pieces);
  plan.yaw = 0.3;
  return plan;
}

class PlanRecordTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("morphplan_plan_record_" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string write(const std::string& text, const std::string& name = "plan.json") {
    const std::string path = (dir / name).string();
    std::ofstream(path) << text;
    return path;
  }
  /** Writes a mutated copy of the plan JSON and expects an InputError naming the file and key. */
  void expectError(const std::function<void(json&)>& mutate, const std::string& key) {
    json j = toJson(makePlan());
    mutate(j);
    const std::string path = write(j.dump());
    try {
      readPlanFile(path);
      ADD_FAILURE() << "no InputError for " << key;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), path);
      EXPECT_THAT(e.what(), HasSubstr(key));
    }
  }
  fs::path dir;
};

TEST_F(PlanRecordTest, HasTheContractKeys) {
  const json j = toJson(makePlan());
  for (const char* key : {"status", "pipeline", "seed", "scene", "frontend", "metrics", "trajectory",
                          "radius_mode", "payload", "message", "attempts", "wall_time_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j.size(), 12u) << "frontend_only is written only for a --frontend-only plan";
  PlanRecord frontendOnly = makePlan();
  frontendOnly.frontendOnly = true;
  EXPECT_EQ(toJson(frontendOnly)["frontend_only"], true);
  EXPECT_EQ(j["status"], "success");
  EXPECT_EQ(j["scene"]["bounds"]["max"][0], 10.1);
  EXPECT_EQ(j["frontend"]["waypoints"][2].size(), 5u);
  EXPECT_EQ(j["frontend"]["expanded_nodes"], 12345);
  EXPECT_TRUE(j["frontend"].contains("wall_time_s"));
  EXPECT_TRUE(j["frontend"].contains("cost"));
  EXPECT_TRUE(j["metrics"]["min_clearance_m"].is_null());
  const json& piece = j["trajectory"]["pieces"][1];
  EXPECT_EQ(piece["coefficients"].size(), 6u);
  EXPECT_EQ(piece["coefficients"][0].size(), 4u);
  EXPECT_EQ(piece["coefficients"][4][2], makePlan().trajectory.pieces()[1].coefficients(4, 2));
  // Samples at 100 Hz including T.
  const json& s = j["trajectory"]["samples"];
  const double T = makePlan().trajectory.duration();
  EXPECT_EQ(s["t"].size(), static_cast<std::size_t>(std::ceil(T / 0.01 - 1e-9)) + 1);
  EXPECT_EQ(s["t"].back(), T);
  EXPECT_NEAR(s["t"][1].get<double>(), 0.01, 1e-15);
  for (const char* key : {"p", "v", "a", "jerk", "r", "r_dot", "r_ddot", "q", "omega"})
    EXPECT_EQ(s[key].size(), s["t"].size()) << key;
  EXPECT_EQ(s["q"][0].size(), 4u);
  EXPECT_EQ(s["omega"][0].size(), 3u);
  const Eigen::Vector4d p = makePlan().trajectory.evaluate(0.5);
  EXPECT_EQ(s["p"][50][1], p[1]);
  EXPECT_EQ(s["r"][50], p[3]);
}

TEST_F(PlanRecordTest, RoundTripsExactly) {
  const PlanRecord plan = makePlan();
  const std::string path = write(toJson(plan).dump(2));
  const PlanRecord back = readPlanFile(path);
  EXPECT_EQ(back.status, plan.status);
  EXPECT_EQ(back.message, plan.message);
  EXPECT_EQ(back.pipeline, plan.pipeline);
  EXPECT_EQ(back.seed, plan.seed);
  EXPECT_EQ(back.scenePath, plan.scenePath);
  EXPECT_EQ(back.sceneName, plan.sceneName);
  EXPECT_EQ(back.boundsMin, plan.boundsMin);
  EXPECT_EQ(back.boundsMax, plan.boundsMax);
  EXPECT_EQ(back.radiusMode, plan.radiusMode);
  ASSERT_TRUE(back.payload.has_value());
  EXPECT_EQ(back.payload->size, plan.payload->size);
  EXPECT_EQ(back.payload->mass, plan.payload->mass);
  EXPECT_EQ(back.payload->offset, plan.payload->offset);
  EXPECT_EQ(back.frontend.frontend, plan.frontend.frontend);
  EXPECT_EQ(back.frontend.status, plan.frontend.status);
  ASSERT_EQ(back.frontend.waypoints.size(), plan.frontend.waypoints.size());
  for (std::size_t i = 0; i < plan.frontend.waypoints.size(); ++i) {
    const Waypoint &a = plan.frontend.waypoints[i], &b = back.frontend.waypoints[i];
    EXPECT_EQ(a.t, b.t);
    EXPECT_EQ(a.p, b.p);
    EXPECT_EQ(a.r, b.r);
    EXPECT_EQ(a.hasVelocity, b.hasVelocity);
    EXPECT_EQ(a.v, b.v);
    EXPECT_EQ(a.vr, b.vr);
  }
  EXPECT_EQ(back.frontend.stats.expandedNodes, plan.frontend.stats.expandedNodes);
  EXPECT_EQ(back.frontend.stats.wallTimeS, plan.frontend.stats.wallTimeS);
  EXPECT_EQ(back.frontend.stats.cost, plan.frontend.stats.cost);
  EXPECT_EQ(back.frontend.stats.pathLength, plan.frontend.stats.pathLength);
  ASSERT_EQ(back.metrics.size(), plan.metrics.size());
  for (const auto& [key, value] : plan.metrics) {
    if (std::isnan(value)) {
      EXPECT_TRUE(std::isnan(back.metrics.at(key))) << key;
    } else {
      EXPECT_EQ(back.metrics.at(key), value) << key;
    }
  }
  EXPECT_EQ(back.yaw, plan.yaw);
  ASSERT_EQ(back.trajectory.pieceCount(), plan.trajectory.pieceCount());
  for (std::size_t i = 0; i < plan.trajectory.pieceCount(); ++i) {
    EXPECT_EQ(back.trajectory.pieces()[i].duration, plan.trajectory.pieces()[i].duration);
    EXPECT_EQ(back.trajectory.pieces()[i].coefficients, plan.trajectory.pieces()[i].coefficients);
  }
  // Writing the read plan again gives the same bytes.
  EXPECT_EQ(toJson(back).dump(), toJson(plan).dump());
}

TEST_F(PlanRecordTest, FrontendOnlyAndFailedPlansRoundTrip) {
  PlanRecord plan;
  plan.status = PlanStatus::GoalInCollision;
  plan.message = "goal (1, 2, 3) r = 0.131: in collision";
  const json j = toJson(plan);
  EXPECT_TRUE(j["payload"].is_null());
  EXPECT_TRUE(j["trajectory"]["pieces"].empty());
  EXPECT_TRUE(j["trajectory"]["samples"]["t"].empty());
  const PlanRecord back = readPlanFile(write(j.dump()));
  EXPECT_EQ(back.status, PlanStatus::GoalInCollision);
  EXPECT_EQ(back.message, plan.message);
  EXPECT_FALSE(back.payload.has_value());
  EXPECT_TRUE(back.trajectory.empty());
  EXPECT_TRUE(back.frontend.waypoints.empty());
}

TEST_F(PlanRecordTest, StatusStringsAndExitCodes) {
  const std::vector<std::pair<PlanStatus, std::string>> all = {
      {PlanStatus::Success, "success"},
      {PlanStatus::NoPath, "no_path"},
      {PlanStatus::Timeout, "timeout"},
      {PlanStatus::OutOfNodes, "out_of_nodes"},
      {PlanStatus::StartInCollision, "start_in_collision"},
      {PlanStatus::GoalInCollision, "goal_in_collision"},
      {PlanStatus::OptimizerFailed, "optimizer_failed"},
      {PlanStatus::VerificationFailed, "verification_failed"},
      {PlanStatus::Unreachable, "unreachable"},
      {PlanStatus::DynamicUnsupported, "dynamic_unsupported"}};
  for (const auto& [status, text] : all) {
    EXPECT_EQ(toString(status), text);
    EXPECT_EQ(parsePlanStatus(text, "x"), status);
    EXPECT_EQ(exitCodeOf(status), status == PlanStatus::Success ? 0 : 1);
  }
  EXPECT_THROW(parsePlanStatus("Success", "x"), InputError);
}

TEST_F(PlanRecordTest, MissingFileAndNotJson) {
  const std::string missing = (dir / "absent.json").string();
  try {
    readPlanFile(missing);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), missing);
  }
  for (const std::string text : {"", "{\"status\": ", "not json", "[1, 2]", "\x01\x02"}) {
    const std::string path = write(text);
    EXPECT_THROW(readPlanFile(path), InputError) << text;
  }
}

TEST_F(PlanRecordTest, DeeplyNestedJsonIsRejectedWithoutRecursion) {
  json j = toJson(makePlan());
  const std::string text = j.dump();
  const std::string deep = std::string(200000, '[') + std::string(200000, ']');
  const std::string path = write(text.substr(0, text.size() - 1) + ",\"extra\":" + deep + "}");
  try {
    readPlanFile(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("nested"));
  }
}

TEST_F(PlanRecordTest, MissingKeys) {
  for (const char* key : {"status", "trajectory"}) expectError([&](json& j) { j.erase(key); }, key);
  expectError([](json& j) { j["scene"]["bounds"].erase("max"); }, "scene.bounds.max");
  expectError([](json& j) { j["trajectory"].erase("pieces"); }, "trajectory.pieces");
  expectError([](json& j) { j["trajectory"]["pieces"][1].erase("coefficients"); },
              "trajectory.pieces[1].coefficients");
  expectError([](json& j) { j["trajectory"]["pieces"][1].erase("duration"); },
              "trajectory.pieces[1].duration");
  expectError([](json& j) { j["frontend"].erase("waypoints"); }, "frontend.waypoints");
}

TEST_F(PlanRecordTest, MinimalHandWrittenPlanReads) {
  // What the bad-input corpus feeds `track`: only the status and the pieces.
  const std::string path = write(
      "{\"status\": \"success\", \"trajectory\": {\"pieces\": [{\"duration\": 1.0, \"coefficients\": "
      "[[0,0,1,0.2],[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,0]]}]}}");
  const PlanRecord plan = readPlanFile(path);
  EXPECT_EQ(plan.status, PlanStatus::Success);
  ASSERT_EQ(plan.trajectory.pieceCount(), 1u);
  EXPECT_EQ(plan.trajectory.evaluate(0.5), Eigen::Vector4d(0, 0, 1, 0.2));
  EXPECT_TRUE(plan.frontend.waypoints.empty());
  EXPECT_TRUE(plan.metrics.empty());
  EXPECT_FALSE(plan.payload.has_value());
  EXPECT_EQ(plan.yaw, 0.0);
}

TEST_F(PlanRecordTest, BadValues) {
  expectError([](json& j) { j["status"] = "great"; }, "status");
  expectError([](json& j) { j["seed"] = -3; }, "seed");
  expectError([](json& j) { j["seed"] = 1.5; }, "seed");
  expectError([](json& j) { j["trajectory"]["pieces"][0]["duration"] = nullptr; },
              "trajectory.pieces[0].duration");
  expectError([](json& j) { j["trajectory"]["pieces"][2]["duration"] = -0.5; },
              "trajectory.pieces[2].duration");
  expectError([](json& j) { j["trajectory"]["pieces"][2]["duration"] = 0.0; },
              "trajectory.pieces[2].duration");
  expectError([](json& j) { j["trajectory"]["pieces"][0]["duration"] = "1"; },
              "trajectory.pieces[0].duration");
  expectError([](json& j) { j["frontend"]["waypoints"][1] = {1, 2, 3}; }, "frontend.waypoints[1]");
  expectError([](json& j) { j["frontend"]["waypoints"][1][4] = "r"; }, "frontend.waypoints[1][4]");
  expectError([](json& j) { j["metrics"]["pce"] = "high"; }, "metrics.pce");
  expectError([](json& j) { j["scene"]["bounds"]["min"] = {0, 0}; }, "scene.bounds.min");
  expectError([](json& j) { j["payload"]["mass"] = -1; }, "payload.mass");
  expectError([](json& j) { j["payload"]["shape"] = "sphere"; }, "payload.shape");
  expectError([](json& j) { j["pipeline"] = 3; }, "pipeline");
  expectError([](json& j) { j["scene"] = "here"; }, "scene");
  expectError([](json& j) { j["scene"]["name"] = 5; }, "scene.name");
  expectError([](json& j) { j["metrics"] = {1, 2}; }, "metrics");
  expectError([](json& j) { j["frontend"]["expanded_nodes"] = -1; }, "frontend.expanded_nodes");
  expectError([](json& j) { j["frontend"]["velocities"] = {nullptr}; }, "frontend.velocities");
  expectError([](json& j) { j["trajectory"]["yaw"] = "north"; }, "trajectory.yaw");
}

TEST_F(PlanRecordTest, WrongCoefficientShapes) {
  expectError([](json& j) { j["trajectory"]["pieces"][0]["coefficients"].erase(5); },
              "trajectory.pieces[0].coefficients");
  expectError([](json& j) { j["trajectory"]["pieces"][1]["coefficients"][3].push_back(1.0); },
              "trajectory.pieces[1].coefficients[3]");
  expectError([](json& j) { j["trajectory"]["pieces"][1]["coefficients"][3] = 2.0; },
              "trajectory.pieces[1].coefficients[3]");
  expectError([](json& j) { j["trajectory"]["pieces"][1]["coefficients"][3][2] = nullptr; },
              "trajectory.pieces[1].coefficients[3][2]");
  expectError([](json& j) { j["trajectory"]["pieces"] = json::object(); }, "trajectory.pieces");
}

TEST_F(PlanRecordTest, OverflowingNumberIsRejected) {
  // nlohmann never writes these, but a hand-edited file might hold a literal too large for a double.
  std::string text = toJson(makePlan()).dump();
  const std::string needle = "\"duration\":";
  const std::size_t pos = text.find(needle, text.find("\"pieces\""));
  ASSERT_NE(pos, std::string::npos);
  text.insert(pos + needle.size(), "1e999,\"x\":");
  try {
    readPlanFile(write(text));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("1e999"));
    EXPECT_EQ(e.where(), (dir / "plan.json").string());
  }
}

}  // namespace
}  // namespace morphplan
