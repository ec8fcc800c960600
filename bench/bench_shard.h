#pragma once
// Sharding of a bench's runs and the shard file (DIR/shard.yaml) every bench run leaves
// beside its tables, so that `morphplan bench merge` can rebuild the unsharded tables.
//
// The split: run k (0-based, in the bench's own run order) belongs to shard k mod N + 1 of
// `--shard i/N`. Every run keeps the seed it has in the unsharded bench (seed + k), so the
// union of the shards is the unsharded run, run for run.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace morphplan {

/** Shard i of N (1-based); the default 1/1 is the whole bench. */
struct Shard {
  int index = 1;
  int count = 1;
  /** Whether run k (0-based) belongs to this shard. */
  bool owns(std::size_t run) const {
    return static_cast<int>(run % static_cast<std::size_t>(count)) == index - 1;
  }
  /** "i/N". */
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/** Parses "i/N" with 1 <= i <= N <= 100000; InputError naming `option` otherwise. */
Shard parseShard(const std::string& text, const std::string& option = "--shard");

/** One output file of a bench: its name inside the output folder and its content. */
struct BenchFile {
  std::string name;
  std::string content;
};

/** The content of DIR/shard.yaml. */
struct ShardFile {
  /** Bench name: table1, frontends, figure8, collision. */
  std::string bench;
  Shard shard;
  /** Runs of the whole (unsharded) bench. */
  std::size_t runs = 0;
  /** The options that shape the tables; shards merge only with identical options. */
  YAML::Node options;
  /** The bench's per-run (or per-row) results, exact. */
  YAML::Node records;
  /** Bench-wide context (host, start time, timings). */
  YAML::Node context;
  /** The folder it was read from (empty when not read), for error messages. */
  std::string dir;
};

/** The shard file's name inside an output folder. */
inline const char* const kShardFileName = "shard.yaml";

/** YAML text of a shard file. */
std::string shardFileText(const ShardFile& file);
/** Reads DIR/shard.yaml; InputError naming `dir` when absent or malformed. */
ShardFile readShardFile(const std::string& dir);

/** A double as text that reads back to the same bits (17 significant digits; nan, inf). */
std::string exactNumber(double x);
/** Reads an exactNumber (or any number); InputError naming `where` otherwise. */
double readNumber(const YAML::Node& node, const std::string& where);
/** Reads a non-negative integer; InputError naming `where` otherwise. */
std::uint64_t readCount(const YAML::Node& node, const std::string& where);
/** Reads a string; InputError naming `where` otherwise. */
std::string readText(const YAML::Node& node, const std::string& where);

}  // namespace morphplan
