#pragma once
// Files of the tests: shipped configs in the source tree, scratch directories in the build tree.
#include <string>

namespace morphplan::test {

/** `relative` under the repository root, e.g. "configs/maps/geb079.bt". */
std::string sourcePath(const std::string& relative);

/** The shipped geb079 map (configs/maps/geb079.bt, 0.08 m). */
std::string geb079Path();

/** The whole file as bytes (empty when it cannot be read). */
std::string readBytes(const std::string& path);

/** Replaces the file with `bytes`. */
void writeBytes(const std::string& path, const std::string& bytes);

/** The shipped pipeline configs/pipelines/<shippedName> written to `outPath` with time budgets no
 *  loaded machine reaches (front-end 60 s, optimizer 60 s, total 180 s), for tests whose answer
 *  must not depend on the clock: a stage stopped by its budget answers by design by the load.
 *  Returns `outPath`, or an empty string when the file has no `time_budget_s: {...}` line. */
std::string writeUnhurriedPipeline(const std::string& shippedName, const std::string& outPath);

/** A fresh, empty scratch directory `<build>/test_scratch/<name>`. */
std::string scratchDir(const std::string& name);

}  // namespace morphplan::test
