#pragma once
// The page `morphplan view` writes: the bundled viewer (viewer/dist) with its data inlined as
// JSON (docs/VIEWER.md): the scene with its map as merged boxes (core/octree_boxes.h), the robot,
// the plans (optimised trajectories sampled at 100 Hz, or front-end paths) and the tracking logs
// (pipeline/track_csv.h), numbers rounded so the page carries no noise and stays small.
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/plan_record.h"
#include "core/scene.h"

namespace morphplan::app {

/** The page data. @param planPaths the files `plans` were read from (labels, file names);
 *  @param logPaths tracking CSVs (InputError naming a bad one); @param title page title (empty:
 *  "morphplan: <scene>"); @param maxBoxes the map is coarsened until it fits in this many boxes. */
nlohmann::json viewPageData(const Scene& scene, const std::vector<PlanRecord>& plans,
                            const std::vector<std::string>& planPaths,
                            const std::vector<std::string>& logPaths, const std::string& title,
                            std::size_t maxBoxes);

/** The self-contained HTML page: the bundle's viewer.js and viewer.css with `data` inlined.
 *  InputError when the bundle is missing or cannot be inlined. */
std::string viewPageHtml(const nlohmann::json& data);

/** Directory holding viewer.js (+ viewer.css): $MORPHPLAN_VIEWER_DIST, the source tree's
 *  viewer/dist, or the installed share/morphplan/viewer. InputError when none has it. */
std::filesystem::path findViewerBundle();

}  // namespace morphplan::app
