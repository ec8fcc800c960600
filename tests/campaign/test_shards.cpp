// The shard split, the exact numbers and the shard file round trip that `bench merge` relies on.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "bench/bench_shard.h"
#include "core/errors.h"

namespace morphplan {
namespace {

TEST(Shard, EveryRunBelongsToExactlyOneShard) {
  for (int n = 1; n <= 7; ++n)
    for (std::size_t k = 0; k < 50; ++k) {
      int owners = 0;
      for (int i = 1; i <= n; ++i) owners += Shard{i, n}.owns(k) ? 1 : 0;
      EXPECT_EQ(owners, 1) << "run " << k << " of " << n << " shards";
      EXPECT_TRUE((Shard{static_cast<int>(k % n) + 1, n}.owns(k)));
    }
}

TEST(Shard, ParsesIOfNAndRejectsTheRest) {
  const Shard s = parseShard("3/8");
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 8);
  EXPECT_EQ(s.text(), "3/8");
  for (const char* bad :
       {"0/4", "5/4", "x", "1/0", "-1/4", "+1/4", " 1/4", "1/4 ", "1//4", "", "/", "1/100001"}) {
    try {
      parseShard(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), "--shard") << bad;
    }
  }
}

TEST(ShardFile, NumbersReadBackToTheSameBits) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  std::vector<double> xs{
      0.1, 1.0 / 3.0, 5e-324, 1.7976931348623157e308, -0.0, std::numeric_limits<double>::infinity()};
  for (int k = 0; k < 2000; ++k) xs.push_back(u(rng) * std::pow(10.0, static_cast<int>(rng() % 40) - 20));
  for (const double x : xs) {
    const double y = readNumber(YAML::Node(exactNumber(x)), "x");
    EXPECT_EQ(std::memcmp(&x, &y, sizeof x), 0) << exactNumber(x);
  }
  EXPECT_TRUE(std::isnan(readNumber(YAML::Node(exactNumber(std::nan(""))), "x")));
  EXPECT_THROW(readNumber(YAML::Node("1.5x"), "x"), InputError);
}

TEST(ShardFile, RoundTripsThroughTheFolder) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("morphplan_shard_file_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  ShardFile f;
  f.bench = "figure8";
  f.shard = {2, 3};
  f.runs = 5;
  f.options["seed"] = "4";
  f.records = YAML::Node(YAML::NodeType::Sequence);
  YAML::Node r;
  r["run"] = 1;
  r["rmse_m"] = exactNumber(0.1);
  f.records.push_back(r);
  std::ofstream(dir / kShardFileName) << shardFileText(f);
  const ShardFile g = readShardFile(dir.string());
  EXPECT_EQ(g.bench, "figure8");
  EXPECT_EQ(g.shard.text(), "2/3");
  EXPECT_EQ(g.runs, 5u);
  EXPECT_EQ(g.dir, dir.string());
  ASSERT_EQ(g.records.size(), 1u);
  EXPECT_EQ(readNumber(g.records[0]["rmse_m"], "rmse"), 0.1);
  EXPECT_TRUE(g.context.IsMap());  // never assigned: written as {}, not as nothing
  std::ofstream(dir / kShardFileName) << "bench: figure8\nshard: 4/3\nruns: 1\noptions: {}\nrecords: []\n";
  EXPECT_THROW(readShardFile(dir.string()), InputError);
  fs::remove_all(dir);
  EXPECT_THROW(readShardFile(dir.string()), InputError);
}

}  // namespace
}  // namespace morphplan
