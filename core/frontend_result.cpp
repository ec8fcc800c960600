#include "core/frontend_result.h"

namespace morphplan {

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::Success: return "success";
    case PlanStatus::NoPath: return "no_path";
    case PlanStatus::Timeout: return "timeout";
    case PlanStatus::OutOfNodes: return "out_of_nodes";
    case PlanStatus::StartInCollision: return "start_in_collision";
    case PlanStatus::GoalInCollision: return "goal_in_collision";
    case PlanStatus::OptimizerFailed: return "optimizer_failed";
    case PlanStatus::VerificationFailed: return "verification_failed";
    case PlanStatus::Unreachable: return "unreachable";
    case PlanStatus::DynamicUnsupported: return "dynamic_unsupported";
  }
  return "unknown";
}

int exitCodeOf(PlanStatus status) {
  return status == PlanStatus::Success ? 0 : 1;
}

}  // namespace morphplan
