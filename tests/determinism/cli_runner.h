#pragma once
// Runs the real `morphplan` binary (MORPHPLAN_CLI_PATH) for the determinism tests and reads
// what it wrote; timing fields are stripped before outputs are compared.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace morphplan::testing_cli {

namespace fs = std::filesystem;

/** Exit code of a finished command, -1 when it was killed by a signal. */
struct RunResult {
  int exitCode = -1;
  std::string stderrText;
};

inline std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/** Runs `morphplan args...` with stdout and stderr in files under `dir`; `timeout` guards hangs. */
inline RunResult runCli(const std::vector<std::string>& args, const fs::path& dir, int timeoutS = 300) {
  std::string cmd = "timeout " + std::to_string(timeoutS) + " " + shellQuote(MORPHPLAN_CLI_PATH);
  for (const auto& a : args) cmd += " " + shellQuote(a);
  const fs::path err = dir / "stderr.txt";
  cmd +=
      " > " + shellQuote((dir / "stdout.txt").string()) + " 2> " + shellQuote(err.string()) + " < /dev/null";
  const int status = std::system(cmd.c_str());
  RunResult r;
  if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  r.stderrText = readFile(err);
  return r;
}

/** Whether `morphplan <words...> --help` exists (a command not landed yet prints an error). */
inline bool commandExists(const std::vector<std::string>& words, const fs::path& dir) {
  std::vector<std::string> args = words;
  args.push_back("--help");
  const RunResult r = runCli(args, dir, 60);
  const std::string out = readFile(dir / "stdout.txt");
  // The usage line names the command itself; an unknown subcommand prints its parent's usage.
  std::string usage;
  for (const auto& w : words) usage += " " + w;
  return r.exitCode == 0 && out.find(usage + " [OPTIONS]") != std::string::npos;
}

/** A fresh scratch directory named for the test. */
inline fs::path scratchDir(const std::string& name) {
  const fs::path dir = fs::path(MORPHPLAN_BINARY_DIR) / "test_scratch" / ("determinism_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/** Removes the CSV columns whose header ends in "_time_s" (wall-clock measurements). */
inline std::string stripTimingColumns(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  std::vector<bool> keep;
  bool header = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    if (header) {
      for (const auto& c : cells) {
        const std::string suffix = "_time_s";
        keep.push_back(
            !(c.size() >= suffix.size() && c.compare(c.size() - suffix.size(), suffix.size(), suffix) == 0));
      }
      header = false;
    }
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (i >= keep.size() || keep[i]) out += cells[i] + ",";
    out += "\n";
  }
  return out;
}

}  // namespace morphplan::testing_cli
