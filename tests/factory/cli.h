#pragma once
// The real `morphplan` binary run as a process by the CLI tests: exit code, stdout and stderr.
#include <string>

namespace morphplan::test {

/** What one run of the command line printed, and how it ended. */
struct CliRun {
  /** Exit status; -1 when the process was killed by a signal. */
  int code = -1;
  /** Everything written to standard output. */
  std::string out;
  /** Everything written to standard error. */
  std::string err;
};

/** Runs `[env] cli args` through the shell, stdin from /dev/null. `args` and `env` are shell
 *  text (the caller quotes paths with spaces); `env` is a prefix such as `env -u VAR` or
 *  `env VAR=value`. Output goes through files in a scratch folder of this process, so tests of
 *  one file that ctest runs as parallel processes never read each other's output. */
CliRun runCli(const std::string& cli, const std::string& args, const std::string& env = "");

/** Whether `r` is the contract's bad-input answer: exit 2 and exactly one stderr line that
 *  starts with "error: <prefix>". Returns the failure to report, empty when it is. */
std::string oneLineErrorProblem(const CliRun& r, const std::string& prefix);

}  // namespace morphplan::test
