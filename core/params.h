#pragma once
// Plugin and config parameters read from YAML with key tracking, so that a typo in a config
// ("max_vell") is an error naming the key instead of a silently ignored setting.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace morphplan {

/** A YAML mapping whose reads are recorded; finish() rejects every key nobody read. */
class Params {
 public:
  /** Empty parameters (every get() returns its default). @param context names the source in errors. */
  explicit Params(std::string context = "params");
  /** Wraps a YAML mapping (null is treated as empty). @param context e.g. "pipeline.yaml: frontend.params".
   */
  Params(const YAML::Node& node, std::string context);

  /** True when the key is present. Does not mark it as read. */
  bool has(const std::string& key) const;
  /** Reads a double; InputError if present but not a finite number. */
  double getDouble(const std::string& key, double fallback) const;
  /** Reads a double that must be > 0 (or >= 0 when allowZero). */
  double getPositive(const std::string& key, double fallback, bool allowZero = false) const;
  /** Reads an integer; InputError if present but not an integer in [lo, hi]. */
  int getInt(const std::string& key, int fallback, int lo = -2147483647, int hi = 2147483647) const;
  /** Reads a boolean. */
  bool getBool(const std::string& key, bool fallback) const;
  /** Reads a string. */
  std::string getString(const std::string& key, const std::string& fallback) const;
  /** Reads a string that must be one of `choices`. */
  std::string getChoice(const std::string& key, const std::string& fallback,
                        const std::vector<std::string>& choices) const;
  /** Reads a 3-vector written as [x, y, z]. */
  Eigen::Vector3d getVector3(const std::string& key, const Eigen::Vector3d& fallback) const;
  /** Reads a nested mapping as Params (marks the key read). */
  Params child(const std::string& key) const;
  /** The raw node of a key (marks it read); null if absent. */
  YAML::Node raw(const std::string& key) const;
  /** Every key of the mapping, in file order. */
  std::vector<std::string> keys() const;
  /** Marks a key as read without reading it (for keys consumed by another layer). */
  void markUsed(const std::string& key) const;
  /** Throws InputError naming every key that was never read. */
  void finish() const;
  /** The context string used in error messages. */
  const std::string& context() const { return context_; }
  /** The wrapped node. */
  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node lookup(const std::string& key) const;
  YAML::Node node_;
  std::string context_;
  std::shared_ptr<std::set<std::string>> used_;
};

/** Loads a YAML file, turning parse errors into InputError naming file and line. */
YAML::Node loadYamlFile(const std::string& path);

/** YAML -> JSON for parameter blocks echoed into outputs (numbers and booleans typed, the rest
 *  strings; null or absent -> null). */
nlohmann::json yamlToJson(const YAML::Node& node);

}  // namespace morphplan
