#include "bench/bench_merge.h"

#include <map>
#include <optional>

#include "bench/collision_bench.h"
#include "bench/dynamic_bench.h"
#include "bench/figure8_bench.h"
#include "bench/frontends_bench.h"
#include "bench/maps_bench.h"
#include "bench/table1_bench.h"
#include "core/errors.h"

namespace morphplan {
namespace {

std::string yamlText(const YAML::Node& node) {
  YAML::Emitter out;
  out << node;
  return out.c_str();
}

// The shards must be one bench's 1..N, each once, all with the same options and run count.
std::vector<ShardFile> checkedShards(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw InputError("DIR", "no shard folder given");
  std::vector<ShardFile> files;
  std::map<int, std::string> seen;
  for (const std::string& dir : dirs) {
    files.push_back(readShardFile(dir));
    const ShardFile& f = files.back();
    const ShardFile& first = files.front();
    const std::string& firstDir = dirs.front();
    if (f.bench != first.bench)
      throw InputError(dir, "holds bench " + f.bench + ", but " + firstDir + " holds bench " + first.bench);
    if (f.shard.count != first.shard.count)
      throw InputError(dir, "is shard " + f.shard.text() + ", but " + firstDir + " is of " +
                                std::to_string(first.shard.count) + " shards");
    if (f.runs != first.runs || yamlText(f.options) != yamlText(first.options))
      throw InputError(dir, "was run with other options than " + firstDir);
    const auto [it, fresh] = seen.emplace(f.shard.index, dir);
    if (!fresh) throw InputError(dir, "shard " + f.shard.text() + " again (also in " + it->second + ")");
  }
  const int n = files.front().shard.count;
  for (int i = 1; i <= n; ++i)
    if (!seen.count(i))
      throw InputError(dirs.front(), "shard " + std::to_string(i) + "/" + std::to_string(n) +
                                         " is missing from the folders given");
  // Reordered by copy construction only: assigning a YAML::Node rebinds every node sharing it,
  // so std::sort would scramble the records.
  std::vector<ShardFile> ordered;
  ordered.reserve(files.size());
  for (int i = 1; i <= n; ++i)
    for (const ShardFile& f : files)
      if (f.shard.index == i) ordered.push_back(f);
  return ordered;
}

}  // namespace

std::vector<YAML::Node> recordsInRunOrder(const std::vector<ShardFile>& shards) {
  const std::size_t runs = shards.front().runs;
  // Filled by emplace (construction), never by YAML::Node assignment (see checkedShards).
  std::vector<std::optional<YAML::Node>> slots(runs);
  for (const ShardFile& f : shards) {
    for (const YAML::Node& record : f.records) {
      const std::uint64_t k = readCount(record["run"], f.dir + ": run");
      if (k >= runs || !f.shard.owns(k) || slots[k])
        throw InputError(
            f.dir, "shard " + f.shard.text() + " holds run " + std::to_string(k) + ", which is not its own");
      slots[k].emplace(record);
    }
  }
  std::vector<YAML::Node> out;
  out.reserve(runs);
  for (std::size_t k = 0; k < runs; ++k) {
    if (!slots[k])
      throw InputError(shards[k % shards.size()].dir, "shard " + shards[k % shards.size()].shard.text() +
                                                          " lacks its run " + std::to_string(k));
    out.push_back(*slots[k]);
  }
  return out;
}

std::vector<BenchFile> mergeBenchOutputs(const std::vector<std::string>& dirs) {
  const std::vector<ShardFile> shards = checkedShards(dirs);
  const std::string& bench = shards.front().bench;
  if (bench == "table1") return mergeTable1(shards);
  if (bench == "frontends") return mergeFrontendsBench(shards);
  if (bench == "figure8") return mergeFigure8Bench(shards);
  if (bench == "collision") return mergeCollisionBench(shards);
  if (bench == "maps") return mergeMapsBench(shards);
  if (bench == "dynamic") return mergeDynamicBench(shards);
  throw InputError(dirs.front(), "unknown bench '" + bench + "'");
}

}  // namespace morphplan
