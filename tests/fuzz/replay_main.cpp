// Replays every kept fuzz input (tests/fuzz/regressions/<target>/*) and the seed corpus
// through the fuzz entry points: each must return normally (InputError is caught inside).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>

#include "tests/fuzz/fuzz_support.h"

#define DECLARE(name) extern "C" int morphplan_fuzz_##name(const std::uint8_t*, std::size_t);
DECLARE(scene_yaml)
DECLARE(pipeline_yaml)
DECLARE(robot_model)
DECLARE(octree_file)
DECLARE(plan_json)

namespace fs = std::filesystem;

namespace {

const std::map<std::string, int (*)(const std::uint8_t*, std::size_t)>& targets() {
  static const std::map<std::string, int (*)(const std::uint8_t*, std::size_t)> t = {
      {"scene_yaml", morphplan_fuzz_scene_yaml},
      {"pipeline_yaml", morphplan_fuzz_pipeline_yaml},
      {"robot_model", morphplan_fuzz_robot_model},
      {"octree_file", morphplan_fuzz_octree_file},
      {"plan_json", morphplan_fuzz_plan_json}};
  return t;
}

int replayDirectory(const std::string& target, const fs::path& dir) {
  int n = 0;
  if (!fs::exists(dir)) return 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    targets().at(target)(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    ++n;
  }
  return n;
}

}  // namespace

class FuzzRegression : public ::testing::TestWithParam<std::string> {};

TEST_P(FuzzRegression, KeptInputsAndSeedCorpusDoNotCrash) {
  const fs::path root = fs::path(MORPHPLAN_SOURCE_DIR) / "tests" / "fuzz";
  const int kept = replayDirectory(GetParam(), root / "regressions" / GetParam());
  const int seeds = replayDirectory(GetParam(), root / "corpus" / GetParam());
  EXPECT_GT(kept + seeds, 0) << "no inputs for " << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzRegression,
                         ::testing::Values("scene_yaml", "pipeline_yaml", "robot_model", "octree_file",
                                           "plan_json"),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param;
                         });

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
