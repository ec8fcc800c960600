// The track CSV (pipeline/track_csv.h): what `morphplan track` writes reads back row for row
// and per controller; logs of other tools are read by column names; bad logs are InputErrors
// naming the file and line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <tuple>

#include "core/errors.h"
#include "pipeline/track_csv.h"

namespace morphplan {
namespace {

namespace fs = std::filesystem;

std::string writeTemp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("morphplan_track_csv_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

ClosedLoopResult run(double offset) {
  ClosedLoopResult result;
  for (int i = 0; i < 3; ++i) {
    TrackRow row;
    row.t = 0.01 * i;
    row.pRef = Eigen::Vector3d(1.0 + i, 2.0, 3.0 + offset);
    row.p = row.pRef + Eigen::Vector3d(0.001 * i, -0.002, 0.0);
    row.vRef = row.v = Eigen::Vector3d::Zero();
    row.qRef = row.q = Eigen::Quaterniond::Identity();
    row.rRef = 0.2 - 0.01 * i;
    row.r = row.rRef + 0.0005;
    row.thrusts = Eigen::Vector4d::Constant(2.5);
    row.forceEstimate = row.forceTrue = Eigen::Vector3d::Zero();
    result.rows.push_back(row);
  }
  return result;
}

TEST(TrackCsv, WrittenLogsReadBackPerController) {
  // Two runs in one file (header once), as when comparing controllers.
  const std::string second = trackCsv(run(0.5), "nmpc_enhanced");
  const std::string text = trackCsv(run(0.0), "nmpc") + second.substr(second.find('\n') + 1);
  const TrackLog log = readTrackCsv(writeTemp("two.csv", text));
  ASSERT_EQ(log.series.size(), 2u);
  EXPECT_EQ(log.series[0].controller, "nmpc");
  EXPECT_EQ(log.series[1].controller, "nmpc_enhanced");
  for (std::size_t s = 0; s < 2; ++s) {
    const ClosedLoopResult expected = run(s == 0 ? 0.0 : 0.5);
    const TrackSeries& series = log.series[s];
    ASSERT_EQ(series.t.size(), 3u);
    ASSERT_EQ(series.ref.size(), 9u);
    ASSERT_EQ(series.rRef.size(), 3u);
    ASSERT_EQ(series.rAct.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      const TrackRow& row = expected.rows[i];
      EXPECT_NEAR(series.t[i], row.t, 1e-12);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(series.ref[3 * i + k], row.pRef[k], 1e-8);
        EXPECT_NEAR(series.act[3 * i + k], row.p[k], 1e-8);
      }
      EXPECT_NEAR(series.err[i], (row.p - row.pRef).norm(), 1e-8);
      EXPECT_NEAR(series.rRef[i], row.rRef, 1e-9);
      EXPECT_NEAR(series.rAct[i], row.r, 1e-9);
    }
  }
}

TEST(TrackCsv, ColumnsAreFoundByName) {
  char which = '?';
  std::string quantity;
  const std::vector<std::tuple<std::string, char, std::string>> cases{
      {"p_ref_x", 'r', "x"}, {"p_x", 'a', "x"},   {"Desired Position Y", 'r', "y"},
      {"pz_meas", 'a', "z"}, {"r_ref", 'r', "r"}, {"radius_actual", 'a', "r"},
      {"thrust_1", 'a', ""}, {"v_ref_x", 'r', ""}};
  for (const auto& [name, w, q] : cases) {
    classifyTrackColumn(name, which, quantity);
    EXPECT_EQ(which, w) << name;
    EXPECT_EQ(quantity, q) << name;
  }
  // Another tool's log: comments first, other names and order, quoted cells, no controller.
  const TrackLog log = readTrackCsv(writeTemp("other_tool.csv",
                                              "# exported\n\n"
                                              "time, x, y, z, \"x_des\", y_des, z_des\n"
                                              "0.0, 1, 2, 3, 1, 2, 3.5\n"
                                              "0.1, 1, 2, nan, 1, 2, 3\n"));
  ASSERT_EQ(log.series.size(), 1u);
  EXPECT_EQ(log.series[0].controller, "other_tool");
  EXPECT_EQ(log.series[0].t, (std::vector<double>{0.0, 0.1}));
  EXPECT_NEAR(log.series[0].err[0], 0.5, 1e-12);
  EXPECT_TRUE(std::isnan(log.series[0].act[5]));
  EXPECT_TRUE(log.series[0].rRef.empty());
}

void expectInputError(const std::string& name, const std::string& text, const std::string& needle) {
  const std::string path = writeTemp(name, text);
  try {
    readTrackCsv(path);
    ADD_FAILURE() << name << ": no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
  }
}

TEST(TrackCsv, BadLogsNameTheFileAndTheFault) {
  expectInputError("no_time.csv", "x,y,z,x_ref,y_ref,z_ref\n1,2,3,1,2,3\n", "no time column");
  expectInputError("no_z.csv", "t,x,y,x_ref,y_ref,z_ref\n0,1,2,1,2,3\n",
                   "'z' position column (columns: t, x, y");
  expectInputError("bad_number.csv", "t,x,y,z,x_ref,y_ref,z_ref\n0,1,2,3,1,2,3\n0.1,1,two,3,1,2,3\n",
                   "line 3: 'two' in column 'y' is not a number");
  expectInputError("short_row.csv", "t,x,y,z,x_ref,y_ref,z_ref\n0,1,2\n", "line 2: missing column");
  expectInputError("no_rows.csv", "t,x,y,z,x_ref,y_ref,z_ref\n", "has no rows");
  EXPECT_THROW(readTrackCsv("/nonexistent/track.csv"), InputError);
}

}  // namespace
}  // namespace morphplan
