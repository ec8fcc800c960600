// `morphplan bench maps` on a tiny map built here: a 6 x 4 x 1.6 m box split in two by a wall
// with no opening, so the connectivity verdict of every pair is known from its coordinates.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/factory/files.h"

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code = -1;
  std::string out, err;
};

fs::path workDir() {
  static fs::path dir = [] {
    fs::path d =
        fs::path(MORPHPLAN_BINARY_DIR) / "test_scratch" / ("maps_bench_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// The file's bytes (tests/factory/files.h).
std::string slurp(const fs::path& p) {
  return morphplan::test::readBytes(p.string());
}

CliRun run(const std::string& args) {
  static int counter = 0;
  const fs::path out = workDir() / ("out" + std::to_string(counter) + ".txt");
  const fs::path err = workDir() / ("err" + std::to_string(counter++) + ".txt");
  const std::string cmd = std::string("'") + MORPHPLAN_CLI_PATH + "' " + args + " >'" + out.string() +
                          "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

constexpr double kWallX = 3.0, kWallHalf = 0.1;

/** The split box: x < 2.9 and x > 3.1 are two closed rooms. */
std::string splitScene() {
  static const std::string path = [] {
    const fs::path p = workDir() / "split.yaml";
    std::ofstream(p) << "name: split\n"
                        "map:\n  resolution: 0.1\n  primitives:\n"
                        "    - {type: box, centre: [3.0, 2.0, 0.8], size: [0.2, 4.4, 2.0]}\n"
                        "bounds: {min: [0, 0, 0], max: [6, 4, 1.6]}\n";
    return p.string();
  }();
  return path;
}

using Row = std::map<std::string, std::string>;

/** Splits one CSV line (quoted fields with doubled quotes, RFC 4180). */
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

std::vector<std::string> header(const std::string& csv) {
  return csvFields(csv.substr(0, csv.find('\n')));
}

std::vector<Row> rows(const std::string& csv) {
  std::stringstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> names = csvFields(line);
  std::vector<Row> out;
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = csvFields(line);
    EXPECT_EQ(fields.size(), names.size()) << line;
    Row row;
    for (std::size_t i = 0; i < names.size() && i < fields.size(); ++i) row[names[i]] = fields[i];
    out.push_back(row);
  }
  return out;
}

/** The CSV without its wall-clock columns (`*_time_s`). */
std::string withoutTimes(const std::string& csv) {
  std::ostringstream out;
  const std::vector<std::string> names = header(csv);
  std::stringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    const std::vector<std::string> fields = csvFields(line);
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const std::string& n = names[i];
      if (n.size() < 7 || n.compare(n.size() - 7, 7, "_time_s") != 0) out << fields[i] << '|';
    }
    out << '\n';
  }
  return out.str();
}

CliRun bench(const std::string& outDir, const std::string& extra) {
  return run("bench maps --map '" + splitScene() + "' --out '" + outDir + "' " + extra);
}

TEST(MapsBench, EverySuccessIsReachableAndVerifiedAndTheRunIsDeterministic) {
  const fs::path a = workDir() / "a", b = workDir() / "b";
  const std::string options = "--pairs 3 --seed 4 --min-distance 1.0";
  const CliRun ra = bench(a.string(), options);
  ASSERT_EQ(ra.code, 0) << ra.err;
  const std::string csv = slurp(a / "maps.csv");
  const std::vector<std::string> expected = {"pair",
                                             "start_x",
                                             "start_y",
                                             "start_z",
                                             "goal_x",
                                             "goal_y",
                                             "goal_z",
                                             "distance_m",
                                             "reachable",
                                             "reach_verdict",
                                             "reach_check_time_s",
                                             "pipeline",
                                             "status",
                                             "message",
                                             "read_time_s",
                                             "octree_time_s",
                                             "field_time_s",
                                             "fcl_tree_time_s",
                                             "reachability_time_s",
                                             "frontend_time_s",
                                             "optimizer_time_s",
                                             "verification_time_s",
                                             "total_time_s",
                                             "path_length_m",
                                             "min_radius_m",
                                             "attempts",
                                             "recheck_free"};
  EXPECT_EQ(header(csv), expected);
  const std::vector<Row> table = rows(csv);
  ASSERT_EQ(table.size(), 9u);  // 3 pairs x shape_adaptive, max_size, min_size
  std::map<std::string, int> perPipeline;
  for (const Row& r : table) {
    ++perPipeline[r.at("pipeline")];
    const double sx = std::stod(r.at("start_x")), gx = std::stod(r.at("goal_x"));
    // The oracle: a pair is connected exactly when both ends lie on the same side of the wall.
    const bool sameSide = (sx < kWallX) == (gx < kWallX);
    EXPECT_EQ(r.at("reachable"), sameSide ? "1" : "0") << "pair " << r.at("pair");
    for (const char* c : {"start_x", "goal_x"})
      EXPECT_GT(std::abs(std::stod(r.at(c)) - kWallX), kWallHalf) << "inside the wall";
    const double dx = gx - sx, dy = std::stod(r.at("goal_y")) - std::stod(r.at("start_y")),
                 dz = std::stod(r.at("goal_z")) - std::stod(r.at("start_z"));
    const double distance = std::sqrt(dx * dx + dy * dy + dz * dz);
    EXPECT_NEAR(std::stod(r.at("distance_m")), distance, 1e-6);
    EXPECT_GE(distance, 1.0);
    if (r.at("status") != "success") continue;
    EXPECT_EQ(r.at("reachable"), "1") << "a plan through a closed wall";
    EXPECT_EQ(r.at("recheck_free"), "1") << "pair " << r.at("pair") << " " << r.at("pipeline");
    EXPECT_GE(std::stod(r.at("path_length_m")), distance - 1e-6);
    EXPECT_GE(std::stod(r.at("min_radius_m")), 0.131 - 1e-3);
    EXPECT_LE(std::stod(r.at("min_radius_m")), 0.211 + 1e-3);
    EXPECT_GE(std::stoi(r.at("attempts")), 1);
  }
  EXPECT_EQ(perPipeline,
            (std::map<std::string, int>{{"shape_adaptive", 3}, {"max_size", 3}, {"min_size", 3}}));
  // Every reachable pair of this open room verifies in the adaptive mode (the target).
  for (const Row& r : table)
    if (r.at("pipeline") == "shape_adaptive" && r.at("reachable") == "1") {
      EXPECT_EQ(r.at("status"), "success") << "pair " << r.at("pair");
    }
  const std::string md = slurp(a / "maps.md");
  for (const char* name : {"| shape_adaptive |", "| max_size |", "| min_size |"})
    EXPECT_NE(md.find(name), std::string::npos) << md;

  const CliRun rb = bench(b.string(), options);
  ASSERT_EQ(rb.code, 0) << rb.err;
  EXPECT_EQ(withoutTimes(csv), withoutTimes(slurp(b / "maps.csv")));
}

TEST(MapsBench, PairsArePrefixStableAndCrossingPairsAreUnreachable) {
  // More pairs with one cheap pipeline: pairs 0..2 are those of a 3-pair run with the same seed.
  const fs::path few = workDir() / "few", many = workDir() / "many";
  ASSERT_EQ(bench(few.string(), "--pairs 3 --seed 9 --pipelines min_size").code, 0);
  const CliRun r = bench(many.string(), "--pairs 8 --seed 9 --pipelines min_size");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<Row> a = rows(slurp(few / "maps.csv")), b = rows(slurp(many / "maps.csv"));
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 8u);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (const char* c : {"start_x", "start_y", "start_z", "goal_x", "goal_y", "goal_z"})
      EXPECT_EQ(a[i].at(c), b[i].at(c));
  int crossing = 0;
  for (const Row& row : b) {
    const bool cross = (std::stod(row.at("start_x")) < kWallX) != (std::stod(row.at("goal_x")) < kWallX);
    if (!cross) continue;
    ++crossing;
    EXPECT_EQ(row.at("reach_verdict") == "start_enclosed" || row.at("reach_verdict") == "goal_enclosed", true)
        << row.at("reach_verdict");
    EXPECT_EQ(row.at("status"), "unreachable");
  }
  EXPECT_GT(crossing, 0) << "seed 9 should give at least one pair across the wall";

  // Shards 1/2 and 2/2, merged: the unsharded table, apart from the wall-clock columns.
  std::string dirs;
  for (const char* shard : {"1/2", "2/2"}) {
    const fs::path dir = workDir() / ("shard" + std::string(1, shard[0]));
    ASSERT_EQ(
        bench(dir.string(), "--pairs 3 --seed 9 --pipelines min_size --shard " + std::string(shard)).code, 0);
    dirs += " '" + dir.string() + "'";
  }
  const fs::path merged = workDir() / "merged";
  const CliRun m = run("bench merge" + dirs + " --out '" + merged.string() + "'");
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_EQ(withoutTimes(slurp(merged / "maps.csv")), withoutTimes(slurp(few / "maps.csv")));
}

// The contract's bad-input form: exit 2, exactly one line "error: <option>: ...".
void expectOneLineError(const CliRun& r, const std::string& prefix) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("error: " + prefix, 0), 0u) << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "more than one line: " << r.err;
}

TEST(MapsBench, BadInputExitsTwoWithOneLineNamingTheOption) {
  const std::string out = (workDir() / "bad").string();
  expectOneLineError(bench(out, "--pairs 0"), "--pairs:");
  expectOneLineError(bench(out, "--min-distance -1"), "--min-distance:");
  expectOneLineError(bench(out, "--clearance -1"), "--clearance:");
  expectOneLineError(bench(out, "--pipelines no_such_pipeline"), "--pipelines:");
  const fs::path file = workDir() / "a_file";
  std::ofstream(file) << "x";
  expectOneLineError(bench(out, "--cache '" + file.string() + "'"), "--cache:");
  expectOneLineError(
      run("bench maps --map '" + (workDir() / "missing.bt").string() + "' --out '" + out + "'"),
      (workDir() / "missing.bt").string() + ":");
  // No two free points 50 m apart in a 6 m box: the map is named, with what to lower.
  const CliRun far = bench(out, "--pairs 2 --min-distance 50");
  expectOneLineError(far, splitScene() + ":");
  EXPECT_NE(far.err.find("--min-distance"), std::string::npos) << far.err;
}

}  // namespace
