#pragma once
// Figures beside the benchmark tables: each `morphplan bench` command calls one function here
// after writing its CSV, which runs the plotting script (python/morphplan/plots.py) on the
// output directory. Figures need Debian's /usr/bin/python3 with matplotlib (or the interpreter
// named by MORPHPLAN_PYTHON); without it the bench says so on the log and still succeeds.
#include <iosfwd>
#include <string>

#include "bench/figure8_bench.h"

namespace morphplan {

/** The plotting script: the source tree's when present, else the installed copy. */
std::string plotsScriptPath();

/** The interpreter the figures use: $MORPHPLAN_PYTHON, else /usr/bin/python3. Empty when it
 *  does not exist or cannot import matplotlib; `why` then says what is missing. */
std::string plottingPython(std::string& why);

/** Runs the plotting script on `dir` (its stdout goes to `log`'s file descriptor 2). Returns
 *  the script's exit code, or -1 with a line on `log` when no plotting Python is available. */
int runPlots(const std::string& dir, std::ostream& log);

/** After a bench command's tables: writes its figures into `dir`, or one line on `log` saying
 *  why not. Never throws; figures are an extra, the tables are the result. */
void writeBenchFigures(const std::string& dir, std::ostream& log);

/** After `bench figure8`: flies every controller once more at the highest speed, writes the
 *  step logs to `dir`/figure8_tracks.csv (the track CSV of docs/CONTRACT.md, all controllers
 *  in one file), then writes the figures (writeBenchFigures). */
void writeFigure8Figures(const Figure8Options& options, const std::string& dir, std::ostream& log);

}  // namespace morphplan
