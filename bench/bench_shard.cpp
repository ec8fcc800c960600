#include "bench/bench_shard.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.h"

namespace morphplan {
namespace {

// A positive decimal integer without sign, spaces or leading '+'; -1 otherwise.
long parsePositive(const std::string& text) {
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::strtol(text.c_str(), nullptr, 10);
}

}  // namespace

Shard parseShard(const std::string& text, const std::string& option) {
  const std::size_t slash = text.find('/');
  const long i = slash == std::string::npos ? -1 : parsePositive(text.substr(0, slash));
  const long n = slash == std::string::npos ? -1 : parsePositive(text.substr(slash + 1));
  if (i < 0 || n < 0)
    throw InputError(option, "expected i/N (shard i of N, 1 <= i <= N), got '" + text + "'");
  if (n < 1 || n > 100000) throw InputError(option, "N must be in [1, 100000], got '" + text + "'");
  if (i < 1 || i > n) throw InputError(option, "i must be in [1, N], got '" + text + "'");
  return Shard{static_cast<int>(i), static_cast<int>(n)};
}

std::string exactNumber(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

double readNumber(const YAML::Node& node, const std::string& where) {
  const std::string text = readText(node, where);
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') throw InputError(where, "expected a number, got '" + text + "'");
  return x;
}

std::uint64_t readCount(const YAML::Node& node, const std::string& where) {
  const std::string text = readText(node, where);
  if (text.empty() || text.size() > 20 || text.find_first_not_of("0123456789") != std::string::npos)
    throw InputError(where, "expected a non-negative integer, got '" + text + "'");
  return std::strtoull(text.c_str(), nullptr, 10);
}

std::string readText(const YAML::Node& node, const std::string& where) {
  if (!node || !node.IsScalar()) throw InputError(where, "missing or not a scalar");
  return node.Scalar();
}

std::string shardFileText(const ShardFile& file) {
  // A never-assigned node emits nothing at all, which would break the mapping: empty ones are
  // written as {} and [].
  const auto mapOf = [](const YAML::Node& n) { return n.IsMap() ? n : YAML::Node(YAML::NodeType::Map); };
  const auto listOf = [](const YAML::Node& n) {
    return n.IsSequence() ? n : YAML::Node(YAML::NodeType::Sequence);
  };
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "bench" << YAML::Value << file.bench;
  out << YAML::Key << "shard" << YAML::Value << file.shard.text();
  out << YAML::Key << "runs" << YAML::Value << file.runs;
  out << YAML::Key << "options" << YAML::Value << mapOf(file.options);
  out << YAML::Key << "context" << YAML::Value << mapOf(file.context);
  out << YAML::Key << "records" << YAML::Value << listOf(file.records);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

ShardFile readShardFile(const std::string& dir) {
  namespace fs = std::filesystem;
  const fs::path path = fs::path(dir) / kShardFileName;
  if (!fs::is_regular_file(path))
    throw InputError(dir, std::string("no ") + kShardFileName + " (not the output folder of a bench run)");
  const YAML::Node root = [&] {
    try {
      return YAML::LoadFile(path.string());
    } catch (const YAML::Exception& e) {
      throw InputError(path.string(), std::string("malformed YAML: ") + e.what());
    }
  }();
  if (!root.IsMap()) throw InputError(path.string(), "not a shard file");
  const std::string where = path.string();
  ShardFile file;
  file.dir = dir;
  file.bench = readText(root["bench"], where + ": bench");
  file.shard = parseShard(readText(root["shard"], where + ": shard"), where + ": shard");
  file.runs = readCount(root["runs"], where + ": runs");
  file.options = root["options"];
  file.context = root["context"];
  file.records = root["records"];
  if (!file.options.IsMap()) throw InputError(where, "options missing");
  if (!file.records.IsSequence()) throw InputError(where, "records must be a list");
  return file;
}

}  // namespace morphplan
