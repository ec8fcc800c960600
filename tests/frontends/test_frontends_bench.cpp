// The front-end benchmark writes a well-formed OMPL benchmark log.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "bench/frontends_bench.h"

namespace morphplan {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string l; std::getline(s, l);) out.push_back(l);
  return out;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

int leadingInt(const std::string& s) {
  return std::stoi(s.substr(0, s.find(' ')));
}

TEST(FrontendsBench, WritesAParsableOmplBenchmarkLog) {
  FrontendsBenchOptions opt;
  opt.runs = 2;
  opt.seed = 3;
  opt.budgetS = 0.3;
  opt.preset = "pillars";
  opt.length = 12.0;
  opt.frontends = {"kinodynamic_astar", "ompl_rrtconnect"};
  opt.progress = true;
  std::ostringstream progress;
  const FrontendsBenchResult res = runFrontendsBench(opt, progress);
  ASSERT_EQ(res.runs.size(), 4u);
  EXPECT_NE(progress.str().find("4/4"), std::string::npos);
  const auto L = lines(frontendsBenchOmplLog(res, opt));
  // Preamble in the order of OMPL's grammar.
  std::size_t i = 0;
  ASSERT_EQ(L[i++].rfind("OMPL version ", 0), 0u);
  ASSERT_EQ(L[i++], "Experiment morphplan_frontends_pillars");
  const int nExp = leadingInt(L[i]);
  ASSERT_TRUE(endsWith(L[i++], " experiment properties"));
  // Regression: we wrote "name TYPE=value"; OMPL's reader splits on " = " and failed on it.
  const std::regex property(R"(^[A-Za-z_][A-Za-z0-9_]* (REAL|INTEGER|BOOLEAN|VARCHAR\(\d+\)) = \S.*$)");
  for (int k = 0; k < nExp; ++k, ++i) EXPECT_TRUE(std::regex_match(L[i], property)) << L[i];
  ASSERT_EQ(L[i++].rfind("Running on ", 0), 0u);
  ASSERT_EQ(L[i++].rfind("Starting at ", 0), 0u);
  for (int block = 0; block < 2; ++block) {  // setup and cpuinfo multi-line strings
    ASSERT_EQ(L[i++], "<<<|");
    while (i < L.size() && L[i] != "|>>>") ++i;
    ASSERT_LT(i, L.size());
    ++i;
  }
  ASSERT_EQ(L[i++], "3 is the random seed");
  ASSERT_TRUE(endsWith(L[i++], " seconds per run"));
  ASSERT_TRUE(endsWith(L[i++], " MB per run"));
  ASSERT_EQ(L[i++], "2 runs per planner");
  ASSERT_TRUE(endsWith(L[i++], " seconds spent to collect the data"));
  ASSERT_EQ(L[i++], "1 enum type");
  ASSERT_EQ(L[i++].rfind("status|success|no_path|timeout", 0), 0u);
  ASSERT_EQ(L[i++], "2 planners");
  for (const std::string name : {"kinodynamic_astar", "ompl_rrtconnect"}) {
    ASSERT_EQ(L[i++], name);
    ASSERT_EQ(L[i++], "0 common properties");
    const int nProps = leadingInt(L[i]);
    ASSERT_TRUE(endsWith(L[i++], " properties for each run"));
    std::vector<std::string> props;
    for (int k = 0; k < nProps; ++k) {
      const std::string& p = L[i++];
      const std::string type = p.substr(p.rfind(' ') + 1);
      EXPECT_TRUE(type == "REAL" || type == "INTEGER" || type == "BOOLEAN" || type == "ENUM") << p;
      props.push_back(p);
    }
    EXPECT_EQ(props[0], "time REAL");
    EXPECT_EQ(props[1], "solved BOOLEAN");
    ASSERT_EQ(L[i++], "2 runs");
    for (int r = 0; r < 2; ++r) {
      const std::string& row = L[i++];
      int fields = 0;
      for (std::size_t pos = 0; (pos = row.find("; ", pos)) != std::string::npos; pos += 2) ++fields;
      EXPECT_EQ(fields, nProps) << row;
      EXPECT_TRUE(endsWith(row, "; ")) << row;
    }
    ASSERT_EQ(L[i++], ".");
  }
  EXPECT_EQ(i, L.size());
  // The A* solves these short pillar fields and its paths pass the exact check.
  for (const auto& r : res.runs)
    if (r.frontend == "kinodynamic_astar") {
      EXPECT_EQ(r.status, PlanStatus::Success);
      EXPECT_TRUE(r.verified);
      EXPECT_TRUE(r.withinLimits);
      EXPECT_GT(r.meanRadius, 0.2);
    }
  const std::string md = frontendsBenchMarkdown(res, opt);
  EXPECT_NE(md.find("| kinodynamic_astar | 2/2 |"), std::string::npos) << md;
  EXPECT_EQ(lines(frontendsBenchCsv(res)).size(), 5u);
}

TEST(FrontendsBench, UnknownFrontEndIsAnInputError) {
  FrontendsBenchOptions opt;
  opt.runs = 1;
  opt.frontends = {"no_such_planner"};
  std::ostringstream progress;
  EXPECT_THROW(runFrontendsBench(opt, progress), std::exception);
}

}  // namespace
}  // namespace morphplan
