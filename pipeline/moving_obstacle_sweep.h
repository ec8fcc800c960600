#pragma once
// The verifier's `moving_obstacles` check: the body (and payload) at every checked pose against
// every moving shape at that pose's scene time by FCL (collision/moving_obstacle_fcl.h), with a
// conservative sweep in time between poses. Over [t_j, t_j + dt] every body point stays within
// the body sweep bound s_j of pose j (sweep_bound.h) and every obstacle within v_max dt of
// where it is at t_j (a translation no faster than its maxSpeed), so the body at t_j against the
// obstacles at t_j grown by s_j + v_max dt clears the whole interval. Where that grown check
// touches, the interval is halved until it clears, the exact pose touches (a contact), or the
// margin is below the sweep tolerance (a near contact, reported as a failure: conservative).
#include <optional>

#include "pipeline/verification_checks.h"

namespace morphplan {

/** The earliest contact (or near contact) of the checked poses with the scene's moving
 *  obstacles; nullopt when the scene has none or every interval clears. `detail` names the part
 *  (body or payload) and the obstacle. */
std::optional<CheckFailure> firstMovingObstacleContact(const VerificationInput& input,
                                                       const CheckedPoses& poses);

}  // namespace morphplan
