#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/errors.h"
#include "pipeline/pipeline_config.h"

using namespace morphplan;
namespace fs = std::filesystem;

namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "morphplan_test_pipeline";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

std::string errorOf(const std::string& path) {
  try {
    loadPipeline(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Pipeline, ParsesEverySection) {
  const std::string path = writeTemp("full.yaml", R"(
name: demo
mode: max_size
limits: {max_vel: 2.5, max_acc: 4.0, max_radius_rate: 0.2, max_radius_acc: 0.8}
safety_margin_m: 0.04
body: {n_theta: 12, n_l: 3, payload: true}
time_budget_s: {frontend: 0.5, optimizer: 0.7, total: 3.0}
frontend: {type: kinodynamic_astar, params: {w_time: 10}}
optimizer: {type: minco_shape_adaptive}
controller: {type: nmpc}
)");
  const PipelineConfig cfg = loadPipeline(path);
  EXPECT_EQ(cfg.name, "demo");
  EXPECT_EQ(cfg.radiusMode, RadiusMode::MaxSize);
  EXPECT_DOUBLE_EQ(cfg.limits.maxVel, 2.5);
  EXPECT_DOUBLE_EQ(cfg.limits.maxRadiusAcc, 0.8);
  EXPECT_DOUBLE_EQ(cfg.safetyMargin, 0.04);
  EXPECT_EQ(cfg.sampling.nTheta, 12);
  EXPECT_EQ(cfg.sampling.nL, 3);
  EXPECT_TRUE(cfg.usePayload);
  EXPECT_DOUBLE_EQ(cfg.frontendTimeBudgetS, 0.5);
  EXPECT_EQ(cfg.frontend.type, "kinodynamic_astar");
  EXPECT_EQ(cfg.frontend.params["w_time"].as<int>(), 10);
  EXPECT_EQ(cfg.controller.type, "nmpc");
}

TEST(Pipeline, ErrorsNameFileAndField) {
  EXPECT_NE(errorOf(writeTemp("typo.yaml", "mode: adaptive\nlimit: {}\n")).find("unknown key(s): limit"),
            std::string::npos);
  EXPECT_NE(errorOf(writeTemp("neg.yaml", "limits: {max_vel: -1}\n")).find("limits.max_vel: must be > 0"),
            std::string::npos);
  EXPECT_NE(errorOf(writeTemp("mode.yaml", "mode: huge\n")).find("unknown radius mode 'huge'"),
            std::string::npos);
  EXPECT_NE(errorOf(writeTemp("bad.yaml", "mode: [unclosed\n")).find("malformed YAML at line"),
            std::string::npos);
  EXPECT_NE(errorOf(writeTemp("empty.yaml", "")).find("file is empty"), std::string::npos);
  EXPECT_NE(errorOf("/nonexistent/pipeline.yaml").find("/nonexistent/pipeline.yaml: cannot open file"),
            std::string::npos);
  EXPECT_NE(errorOf(writeTemp("params.yaml", "frontend: {type: x, params: [1]}\n")).find("frontend.params"),
            std::string::npos);
  EXPECT_NE(errorOf(writeTemp("nan.yaml", "safety_margin_m: .nan\n")).find("finite"), std::string::npos);
}

TEST(Pipeline, ShippedPipelinesLoad) {
  const fs::path dir = fs::path(MORPHPLAN_SOURCE_DIR) / "configs" / "pipelines";
  if (!fs::exists(dir)) GTEST_SKIP() << "no shipped pipelines yet";
  int n = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(loadPipeline(entry.path().string())) << entry.path();
    ++n;
  }
  EXPECT_GT(n, 0);
}

TEST(PipelineRetry, DefaultsAreTheFormerBehaviour) {
  const PipelineConfig cfg = loadPipeline(writeTemp("no_retry.yaml", "mode: adaptive\n"));
  EXPECT_EQ(cfg.retry.maxRetries, 2);
  EXPECT_DOUBLE_EQ(cfg.retry.weightFactor, 10.0);
  EXPECT_TRUE(cfg.retry.widenMarginOnCollision);
  EXPECT_TRUE(cfg.retry.pinOnCollision);
  const PipelineConfig empty = loadPipeline(writeTemp("empty_retry.yaml", "retry: {}\n"));
  EXPECT_EQ(empty.retry.maxRetries, 2);
}

TEST(PipelineRetry, ReadsEveryKey) {
  const PipelineConfig cfg = loadPipeline(writeTemp(
      "retry.yaml", "retry: {max_retries: 5, weight_factor: 3.5, widen_margin_on_collision: false}\n"));
  EXPECT_EQ(cfg.retry.maxRetries, 5);
  EXPECT_DOUBLE_EQ(cfg.retry.weightFactor, 3.5);
  EXPECT_FALSE(cfg.retry.widenMarginOnCollision);
  EXPECT_EQ(loadPipeline(writeTemp("retry0.yaml", "retry: {max_retries: 0}\n")).retry.maxRetries, 0);
  EXPECT_FALSE(
      loadPipeline(writeTemp("nopin.yaml", "retry: {pin_on_collision: false}\n")).retry.pinOnCollision);
  EXPECT_NE(
      errorOf(writeTemp("pinbad.yaml", "retry: {pin_on_collision: 2}\n")).find("retry.pin_on_collision"),
      std::string::npos);
  EXPECT_EQ(cfg.retry.refineCapRings, 2);
  EXPECT_EQ(loadPipeline(writeTemp("refine0.yaml", "retry: {refine_cap_rings: 0}\n")).retry.refineCapRings,
            0);
  EXPECT_NE(
      errorOf(writeTemp("refinebad.yaml", "retry: {refine_cap_rings: 9}\n")).find("retry.refine_cap_rings"),
      std::string::npos);
}

TEST(PipelineBody, CapRingsKey) {
  EXPECT_EQ(loadPipeline(writeTemp("caps0.yaml", "mode: adaptive\n")).sampling.capRings, 0);
  EXPECT_EQ(loadPipeline(writeTemp("caps1.yaml", "body: {cap_rings: 1}\n")).sampling.capRings, 1);
  EXPECT_NE(errorOf(writeTemp("capsbad.yaml", "body: {cap_rings: -1}\n")).find("body.cap_rings"),
            std::string::npos);
}

TEST(PipelineRetry, BadValuesAndUnknownKeysNameTheKey) {
  EXPECT_NE(errorOf(writeTemp("r1.yaml", "retry: {max_retry: 1}\n")).find("retry: unknown key(s): max_retry"),
            std::string::npos);
  EXPECT_NE(errorOf(writeTemp("r2.yaml", "retry: {max_retries: 11}\n")).find("retry.max_retries"),
            std::string::npos);
  EXPECT_NE(errorOf(writeTemp("r3.yaml", "retry: {max_retries: -1}\n")).find("retry.max_retries"),
            std::string::npos);
  EXPECT_NE(errorOf(writeTemp("r4.yaml", "retry: {weight_factor: 0.5}\n"))
                .find("retry.weight_factor: must be >= 1"),
            std::string::npos);
  EXPECT_NE(errorOf(writeTemp("r5.yaml", "retry: {weight_factor: .nan}\n")).find("retry.weight_factor"),
            std::string::npos);
  EXPECT_NE(errorOf(writeTemp("r6.yaml", "retry: {widen_margin_on_collision: maybe}\n"))
                .find("retry.widen_margin_on_collision"),
            std::string::npos);
  EXPECT_NE(errorOf(writeTemp("r7.yaml", "retry: 3\n")).find("retry"), std::string::npos);
}

TEST(PipelineRetry, FormerOptimizerKeysSayWhereTheyMoved) {
  const std::string retries = errorOf(
      writeTemp("old1.yaml", "optimizer: {type: minco_shape_adaptive, params: {verify_retries: 2}}\n"));
  EXPECT_NE(retries.find("optimizer.params.verify_retries: moved to the pipeline's retry block"),
            std::string::npos)
      << retries;
  EXPECT_NE(retries.find("max_retries"), std::string::npos) << retries;
  const std::string factor = errorOf(
      writeTemp("old2.yaml", "optimizer: {type: minco_shape_adaptive, params: {retry_weight_factor: 10}}\n"));
  EXPECT_NE(factor.find("optimizer.params.retry_weight_factor: moved"), std::string::npos) << factor;
  EXPECT_NE(factor.find("weight_factor"), std::string::npos) << factor;
  EXPECT_EQ(factor.find('\n'), std::string::npos) << "one line";
}
