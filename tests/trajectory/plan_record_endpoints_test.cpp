// The plan JSON's start/goal (scene block) and stage timings: exact round trip, and bad values an
// InputError naming the key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/errors.h"
#include "core/plan_record.h"

namespace morphplan {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

PlanRecord plan() {
  PlanRecord p;
  p.status = PlanStatus::NoPath;
  p.start = PlanEndpoint{Eigen::Vector3d(1.0 / 3.0, -7.52, 1.2), 0.211};
  p.goal = PlanEndpoint{Eigen::Vector3d(21.4, -3.8, 2.0 / 7.0), 0.131};
  StageTimings t;
  double x = 0.1;
  for (const auto& [name, seconds] : t.entries()) {
    (void)seconds;
    t.set(name, x);
    x += 1.0 / 7.0;
  }
  p.timings = t;
  return p;
}

std::string write(const std::string& text) {
  const fs::path path =
      fs::temp_directory_path() / ("plan_endpoints_" + std::to_string(::getpid()) + ".json");
  std::ofstream(path) << text;
  return path.string();
}

TEST(PlanRecordEndpoints, StartGoalAndTimingsRoundTripExactly) {
  const PlanRecord in = plan();
  const json j = toJson(in);
  EXPECT_EQ(j["scene"]["start"]["radius"], 0.211);
  EXPECT_EQ(j["scene"]["goal"]["position"][1], -3.8);
  for (const auto& [name, seconds] : in.timings->entries())
    EXPECT_EQ(j["timings"][name + "_time_s"], seconds);
  const PlanRecord out = readPlanFile(write(j.dump()));
  ASSERT_TRUE(out.start && out.goal && out.timings);
  EXPECT_EQ(out.start->position, in.start->position);
  EXPECT_EQ(out.goal->position, in.goal->position);
  EXPECT_EQ(out.start->radius, in.start->radius);
  EXPECT_EQ(out.goal->radius, in.goal->radius);
  EXPECT_EQ(out.timings->entries(), in.timings->entries());
}

TEST(PlanRecordEndpoints, AbsentWhenNotRecordedAndLaterStagesAreSkipped) {
  PlanRecord bare;
  const json j = toJson(bare);
  EXPECT_FALSE(j["scene"].contains("start"));
  EXPECT_FALSE(j.contains("timings"));
  json later = toJson(plan());
  later["timings"]["teleport_time_s"] = 1.0;  // a stage of some later version
  const PlanRecord out = readPlanFile(write(later.dump()));
  EXPECT_EQ(out.timings->entries(), plan().timings->entries());
}

TEST(PlanRecordEndpoints, BadValuesNameTheKey) {
  const auto expectError = [](const std::function<void(json&)>& mutate, const std::string& key) {
    json j = toJson(plan());
    mutate(j);
    try {
      readPlanFile(write(j.dump()));
      ADD_FAILURE() << "no InputError for " << key;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr(key));
    }
  };
  expectError([](json& j) { j["scene"]["start"]["radius"] = -0.2; }, "scene.start.radius");
  expectError([](json& j) { j["scene"]["goal"].erase("position"); }, "scene.goal.position");
  expectError([](json& j) { j["scene"]["start"]["position"] = {1, 2}; }, "scene.start.position");
  expectError([](json& j) { j["timings"]["field_time_s"] = "slow"; }, "timings.field_time_s");
  expectError([](json& j) { j["timings"] = 3; }, "timings");
}

}  // namespace
}  // namespace morphplan
