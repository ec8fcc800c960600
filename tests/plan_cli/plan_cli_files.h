#pragma once
// What the plan_cli tests share: a scratch folder per test process, the CLI, and the
// grasp_transport scene with an unhurried copy of its pipeline.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "tests/factory/cli.h"
#include "tests/factory/files.h"

namespace morphplan::test::plan_cli {

/** `<build>/test_plan_cli_<pid>`: ctest runs these tests as parallel processes. */
inline std::filesystem::path workDir() {
  static const std::filesystem::path dir = [] {
    std::filesystem::path d =
        std::filesystem::path(MORPHPLAN_BINARY_DIR) / ("test_plan_cli_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

/** `morphplan args` (shell text). */
inline CliRun run(const std::string& args) {
  return runCli(MORPHPLAN_CLI_PATH, args);
}

/** grasp_transport.yaml with budgets no loaded machine reaches: these tests check outputs, not
 *  the clock (regression: a loaded machine timed the plan out). */
inline std::string unhurriedGraspPipeline() {
  static const std::string path =
      writeUnhurriedPipeline("grasp_transport.yaml", (workDir() / "grasp_transport_unhurried.yaml").string());
  return path;
}

/** The grasp_transport scene of seed 1, generated once per process. */
inline std::string graspScene() {
  static const std::string path = [] {
    const CliRun r =
        run("scene generate --preset grasp_transport --seed 1 --out '" + workDir().string() + "'");
    EXPECT_EQ(r.code, 0) << r.err;
    return (workDir() / "grasp_transport.yaml").string();
  }();
  return path;
}

}  // namespace morphplan::test::plan_cli
