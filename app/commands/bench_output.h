#pragma once
// What every `bench` command shares: the output folder, `--shard` and writing the files.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/command.h"
#include "bench/bench_shard.h"
#include "core/errors.h"

namespace morphplan::app {

/** Creates `dir` (and parents); InputError naming `option` when it cannot. */
inline void makeOutputDir(const std::string& dir, const std::string& option = "--out") {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (dir.empty() || !std::filesystem::is_directory(dir, ec))
    throw InputError(option, "cannot create output directory '" + dir + "'");
}

/** Writes each file into `dir` atomically. */
inline void writeBenchFiles(const std::string& dir, const std::vector<BenchFile>& files) {
  for (const BenchFile& f : files)
    writeFileAtomically((std::filesystem::path(dir) / f.name).string(), f.content);
}

/** The content of the file called `name` (empty when absent). */
inline std::string benchFile(const std::vector<BenchFile>& files, const std::string& name) {
  for (const BenchFile& f : files)
    if (f.name == name) return f.content;
  return {};
}

/** Adds `--shard i/N` to a bench command; the text is parsed when the command runs. */
inline void addShardOption(CLI::App& cmd, std::string& text) {
  cmd.add_option("--shard", text,
                 "Run only shard i of N (1 <= i <= N): run k goes to shard k mod N + 1; merge the "
                 "folders with `bench merge`")
      ->default_str("1/1");
}

}  // namespace morphplan::app
