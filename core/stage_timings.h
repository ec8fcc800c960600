#pragma once
// The wall time of each stage of a plan run: what `plan --timings` prints, `bench maps` tabulates
// and the plan JSON holds as `timings`.
#include <string>
#include <utility>
#include <vector>

namespace morphplan {

/** Wall time per stage of one plan run, s (`plan --timings`, `bench maps`, the plan JSON's
 *  `timings` object as `<stage>_time_s`). A stage that did not run stays 0. */
struct StageTimings {
  /** Scene file read and parse. */
  double readS = 0.0;
  /** Octree build (map decode or rasterisation). */
  double octreeS = 0.0;
  /** Signed distance field. */
  double fieldS = 0.0;
  /** FCL octree and body objects. */
  double fclTreeS = 0.0;
  /** Free-space connectivity pre-check (collision/reachability.h). */
  double reachabilityS = 0.0;
  /** Front-end search. */
  double frontendS = 0.0;
  /** Optimizer, summed over the attempts. */
  double optimizerS = 0.0;
  /** Exact verification, summed over the attempts. */
  double verificationS = 0.0;
  /** Writing the outputs. */
  double writeS = 0.0;
  /** The whole command (or bench row), which also holds what no stage above names. */
  double totalS = 0.0;
  /** (stage name, seconds) in report order: read, octree, field, fcl_tree, reachability,
   *  frontend, optimizer, verification, write, total. */
  std::vector<std::pair<std::string, double>> entries() const;
  /** Sets the stage called `name` (a name of entries()); false when there is none. */
  bool set(const std::string& name, double seconds);
};

}  // namespace morphplan
