#include "tests/factory/cli.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "tests/factory/files.h"

namespace morphplan::test {

namespace fs = std::filesystem;

namespace {

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

CliRun runCli(const std::string& cli, const std::string& args, const std::string& env) {
  // A folder per process and a file pair per call: ctest runs one file's tests as parallel
  // processes, each counting from 0 (regression: one test read another's out0.txt).
  static int counter = 0;
  const fs::path dir =
      fs::path(MORPHPLAN_BINARY_DIR) / "test_scratch" / ("cli_io_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string n = std::to_string(counter++);
  const fs::path out = dir / ("out" + n + ".txt"), err = dir / ("err" + n + ".txt");
  const std::string cmd = (env.empty() ? "" : env + " ") + quoted(cli) + " " + args + " >" +
                          quoted(out.string()) + " 2>" + quoted(err.string()) + " </dev/null";
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readBytes(out.string());
  r.err = readBytes(err.string());
  return r;
}

std::string oneLineErrorProblem(const CliRun& r, const std::string& prefix) {
  if (r.code != 2) return "exit " + std::to_string(r.code) + ", not 2: " + r.err;
  if (r.err.rfind("error: " + prefix, 0) != 0) return "does not start with 'error: " + prefix + "': " + r.err;
  if (r.err.empty() || r.err.find('\n') != r.err.size() - 1) return "not exactly one line: " + r.err;
  return "";
}

}  // namespace morphplan::test
