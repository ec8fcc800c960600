#include "pipeline/run_timings.h"

namespace morphplan {
namespace {

double metric(const PlanRecord& record, const char* key) {
  const auto it = record.metrics.find(key);
  return it == record.metrics.end() ? 0.0 : it->second;
}

}  // namespace

StageTimings runTimings(const PlanningProblem& problem, const PlanRecord& record) {
  StageTimings t;
  if (problem.scene) {
    t.readS = problem.scene->loadTimes.readS;
    t.octreeS = problem.scene->loadTimes.octreeS;
  }
  t.fieldS = problem.collision.buildTimes.fieldS;
  t.fclTreeS = problem.collision.buildTimes.fclTreeS;
  t.reachabilityS = metric(record, "reachability_time_s");
  t.frontendS = record.frontend.stats.wallTimeS;
  t.optimizerS = metric(record, "optimizer_time_s");
  t.verificationS = metric(record, "verify_time_s");
  t.totalS = t.readS + t.octreeS + t.fieldS + t.fclTreeS + record.wallTimeS;
  return t;
}

}  // namespace morphplan
