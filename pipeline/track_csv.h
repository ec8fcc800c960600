#pragma once
// The track CSV (docs/CONTRACT.md "Track CSV"): written by `morphplan track` from a closed-loop
// run, read back (by `morphplan view`) with its columns found by name, so logs from other tools
// with a time column and reference/actual position columns read as well.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "pipeline/closed_loop.h"

namespace morphplan {

/** The track CSV of a run (header included). */
std::string trackCsv(const ClosedLoopResult& result, const std::string& controllerName);

/** One controller's rows of a tracking log, in file order. */
struct TrackSeries {
  /** The `controller` column's value (the file stem when the log has none). */
  std::string controller;
  /** Time, s. */
  std::vector<double> t;
  /** Reference and actual positions, m (x, y, z per row, flattened), and the error norm. */
  std::vector<double> ref, act, err;
  /** Reference and actual radius, m (empty when the log has no such column). */
  std::vector<double> rRef, rAct;
};

/** A tracking log: one series per controller, in order of first appearance. */
struct TrackLog {
  std::vector<TrackSeries> series;
};

/** Classifies a column name: `which` is 'r' (reference/desired) or 'a' (actual), `quantity` the
 *  rest ("x", "y", "z" for positions, "r" for the radius; empty when not one word) after
 *  dropping qualifiers ("p", "pos", "world", ...): "p_ref_x" is ('r', "x"), "r" is ('a', "r"). */
void classifyTrackColumn(const std::string& name, char& which, std::string& quantity);

/** Splits one CSV line at commas outside quotes, trimming blanks around each cell. */
std::vector<std::string> splitCsvLine(const std::string& line);

/** Reads a tracking log: leading blank and '#' lines skipped, then a header naming a time column
 *  (t, time, t_s, time_s), reference and actual x, y, z position columns, optionally the radius
 *  and a controller column. InputError naming the file (and line) when it cannot be read, lacks
 *  a column, has a non-number cell ("nan" reads as NaN) or has no rows. */
TrackLog readTrackCsv(const std::string& path);

}  // namespace morphplan
