#pragma once
// The plan grid's reference file (tests/grid/reference_metrics.yaml): per combination the
// expected status, why a failure is expected, and the metrics of the expected success.
// Regenerated on purpose with MORPHPLAN_UPDATE_REFERENCES=1 (see docs/DEVELOPING.md "Tests").
#include <map>
#include <string>

namespace morphplan::test {

/** What one combination is expected to do. */
struct ReferenceEntry {
  /** A PlanStatus string ("success", "no_path", ...). */
  std::string expect;
  /** Why a status other than success is expected (written by a person; required then). */
  std::string reason;
  /** The plan message observed when the entry was written (failures only, for the reader). */
  std::string observed;
  /** Optimizer attempts of the run. */
  int attempts = 0;
  /** Metric name -> value (successes only). */
  std::map<std::string, double> metrics;
};

/** The whole file. */
struct ReferenceFile {
  /** A metric passes when |value - reference| <= absolute + relative |reference|. */
  double relativeTolerance = 1e-6;
  double absoluteTolerance = 1e-9;
  /** Combination key ("frontend/optimizer/scene/mode") -> entry. */
  std::map<std::string, ReferenceEntry> entries;
};

/** Reads the file; an empty ReferenceFile when it does not exist. InputError when malformed. */
ReferenceFile loadReferenceFile(const std::string& path);

/** Writes the file (keys sorted, numbers round-tripping exactly), with a header saying how it
 *  is made. */
void saveReferenceFile(const std::string& path, const ReferenceFile& file);

/** True when MORPHPLAN_UPDATE_REFERENCES=1: the grid writes what it observes instead of
 *  comparing. */
bool referenceUpdateRequested();

/** The command that regenerates the plan grid's references, for failure messages. */
std::string regenerateCommand();

/** Merges `observed` into `file`: new and changed entries replace the old ones; a person's
 *  `reason` is kept while the expected status stays the same. */
void mergeObserved(ReferenceFile& file, const std::map<std::string, ReferenceEntry>& observed);

}  // namespace morphplan::test
