#pragma once
// `morphplan bench merge`: the shard files of one bench's shards -> the tables the unsharded
// bench writes. Every shard 1..N of one bench with identical options must be there, once.
#include <string>
#include <vector>

#include "bench/bench_shard.h"

namespace morphplan {

/** Reads DIR/shard.yaml of every folder, checks that they are the shards 1..N of one bench with
 *  the same options (InputError naming the folder at fault otherwise) and returns the merged
 *  bench's output files. */
std::vector<BenchFile> mergeBenchOutputs(const std::vector<std::string>& dirs);

/** The records of all shards, each tagged with its run index (`run`), in run order; InputError
 *  when a shard holds a run it does not own, or a run is missing. `where` names the shard files. */
std::vector<YAML::Node> recordsInRunOrder(const std::vector<ShardFile>& shards);

}  // namespace morphplan
