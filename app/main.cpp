// morphplan command-line entry: dispatches to the registered commands and maps errors onto
// the contract's exit codes (2 bad input, 1 no solution).
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "app/command.h"
#include "core/errors.h"

namespace morphplan::app {

std::vector<CommandSpec>& commandTable() {
  static std::vector<CommandSpec> table;
  return table;
}

Eigen::Vector3d parseVector3(const std::string& text, const std::string& option) {
  Eigen::Vector3d v;
  std::stringstream ss(text);
  std::string item;
  int i = 0;
  while (std::getline(ss, item, ',')) {
    if (i >= 3) throw InputError(option, "expected x,y,z, got '" + text + "'");
    try {
      std::size_t used = 0;
      v[i] = std::stod(item, &used);
      if (used != item.size()) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
      throw InputError(option, "expected x,y,z numbers, got '" + text + "'");
    }
    if (!std::isfinite(v[i])) throw InputError(option, "values must be finite, got '" + text + "'");
    ++i;
  }
  if (i != 3) throw InputError(option, "expected x,y,z, got '" + text + "'");
  return v;
}

std::uint64_t parseSeed(const std::string& text, const std::string& option) {
  if (text.empty() || text.size() > 20 || text.find_first_not_of("0123456789") != std::string::npos)
    throw InputError(option, "expected a non-negative integer, got '" + text + "'");
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE) throw InputError(option, "out of range: '" + text + "'");
  return v;
}

bool parseHeading(const std::string& text) {
  if (text == "look") return true;
  if (text != "fixed") throw InputError("--heading", "expected fixed or look, got '" + text + "'");
  return false;
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (target.has_parent_path() && !fs::exists(target.parent_path()))
    throw InputError(path, "directory does not exist");
  const fs::path tmp = target.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path, "cannot write file");
    out << content;
    if (!out) throw InputError(path, "cannot write file");
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(path, "cannot write file");
  }
}

}  // namespace morphplan::app

int main(int argc, char** argv) {
  using namespace morphplan;
  CLI::App cli{"morphplan: shape-adaptive planning and control for a morphing quadrotor"};
  cli.require_subcommand(1);
  cli.set_help_all_flag("--help-all", "Show help for every command");
  std::map<std::string, CLI::App*> groups;
  groups["scene"] = cli.add_subcommand("scene", "Generate and inspect scenes")->require_subcommand(1);
  groups["bench"] =
      cli.add_subcommand("bench", "Benchmarks (CSV + markdown into --out)")->require_subcommand(1);
  std::function<int()> run;
  for (auto& spec : app::commandTable()) {
    CLI::App* parent = spec.parent.empty() ? &cli : groups.at(spec.parent);
    CLI::App* sub = parent->add_subcommand(spec.name, spec.description);
    auto body = spec.setup(*sub);
    sub->callback([&run, body] { run = body; });
  }
  // CLI11 reports a mistyped command only as "a subcommand is required", which does not name
  // the word at fault, so the command words are checked first.
  auto knows = [](CLI::App* app, const std::string& word) {
    for (CLI::App* sub : app->get_subcommands([](CLI::App*) { return true; }))
      if (sub->get_name() == word) return true;
    return false;
  };
  if (argc >= 2 && argv[1][0] != '-' && !knows(&cli, argv[1])) {
    std::cerr << "error: " << argv[1] << ": unknown command (see --help)\n";
    return 2;
  }
  if (argc >= 3 && groups.count(argv[1]) && argv[2][0] != '-' && !knows(groups.at(argv[1]), argv[2])) {
    std::cerr << "error: " << argv[1] << " " << argv[2] << ": unknown command (see " << argv[1]
              << " --help)\n";
    return 2;
  }
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  if (!run) {
    std::cerr << "error: no command given (see --help)\n";
    return 2;
  }
  try {
    return run();
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const NoSolutionError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "error: internal: " << e.what() << "\n";
    return 1;
  }
}
