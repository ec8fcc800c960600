#pragma once
// Each `morphplan` command lives in its own file under app/commands and registers itself
// here; main.cpp attaches them to CLI11. (Static registration is safe: command files are
// compiled straight into the executable, not pulled from a static library.)
#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace morphplan::app {

/** Configures a subcommand's options and returns the function that runs it (its exit code). */
using CommandSetup = std::function<std::function<int()>(CLI::App& command)>;

/** A command: its parent group ("" for top level, or "scene", "bench"), name and help. */
struct CommandSpec {
  std::string parent;
  std::string name;
  std::string description;
  CommandSetup setup;
};

/** Every registered command. */
std::vector<CommandSpec>& commandTable();

/** Registers a command at static-initialisation time. */
struct CommandRegistrar {
  explicit CommandRegistrar(CommandSpec spec) { commandTable().push_back(std::move(spec)); }
};

/** Parses "x,y,z" into three finite numbers; InputError naming `option` otherwise. */
Eigen::Vector3d parseVector3(const std::string& text, const std::string& option);

/** Parses a seed: a non-negative 64-bit integer; InputError naming `option` otherwise. */
std::uint64_t parseSeed(const std::string& text, const std::string& option);

/** Parses --heading: "fixed" (false) or "look" (true, FlightOptions::lookWhereYouGo);
 *  InputError naming --heading otherwise. */
bool parseHeading(const std::string& text);

/** Writes `content` to `path` atomically (temp file + rename), so a failed run never leaves a
 *  partial output; InputError naming the path when it cannot be written. */
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace morphplan::app
