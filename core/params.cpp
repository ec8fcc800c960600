#include "core/params.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/errors.h"

namespace morphplan {

void requireFinite(double x, const std::string& where) {
  if (!std::isfinite(x)) throw InputError(where, "must be a finite number");
}

Params::Params(std::string context)
    : node_(YAML::NodeType::Map),
      context_(std::move(context)),
      used_(std::make_shared<std::set<std::string>>()) {}

namespace {
// A missing key yields an invalid node, which cannot even be assigned to, so it is replaced
// before it is stored.
YAML::Node usableMapping(const YAML::Node& node) {
  if (!node || node.IsNull()) return YAML::Node(YAML::NodeType::Map);
  return node;
}
}  // namespace

Params::Params(const YAML::Node& node, std::string context)
    : node_(usableMapping(node)),
      context_(std::move(context)),
      used_(std::make_shared<std::set<std::string>>()) {
  if (!node_.IsMap()) {
    throw InputError(context_, "must be a mapping of key: value");
  }
}

bool Params::has(const std::string& key) const {
  return static_cast<bool>(node_[key]);
}

YAML::Node Params::lookup(const std::string& key) const {
  used_->insert(key);
  return node_[key];
}

void Params::markUsed(const std::string& key) const {
  used_->insert(key);
}

double Params::getDouble(const std::string& key, double fallback) const {
  const YAML::Node n = lookup(key);
  if (!n) return fallback;
  double value = 0.0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "");
    value = n.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(context_ + "." + key, "expected a number");
  }
  requireFinite(value, context_ + "." + key);
  return value;
}

double Params::getPositive(const std::string& key, double fallback, bool allowZero) const {
  const double v = getDouble(key, fallback);
  if (v < 0.0 || (!allowZero && v == 0.0)) {
    std::ostringstream os;
    os << "must be " << (allowZero ? ">= 0" : "> 0") << ", got " << v;
    throw InputError(context_ + "." + key, os.str());
  }
  return v;
}

int Params::getInt(const std::string& key, int fallback, int lo, int hi) const {
  const YAML::Node n = lookup(key);
  if (!n) return fallback;
  long long value = 0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "");
    value = n.as<long long>();
  } catch (const YAML::Exception&) {
    throw InputError(context_ + "." + key, "expected an integer");
  }
  if (value < lo || value > hi) {
    std::ostringstream os;
    os << "must be in [" << lo << ", " << hi << "], got " << value;
    throw InputError(context_ + "." + key, os.str());
  }
  return static_cast<int>(value);
}

bool Params::getBool(const std::string& key, bool fallback) const {
  const YAML::Node n = lookup(key);
  if (!n) return fallback;
  try {
    if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "");
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    throw InputError(context_ + "." + key, "expected true or false");
  }
}

std::string Params::getString(const std::string& key, const std::string& fallback) const {
  const YAML::Node n = lookup(key);
  if (!n) return fallback;
  if (!n.IsScalar()) throw InputError(context_ + "." + key, "expected a string");
  return n.as<std::string>();
}

std::string Params::getChoice(const std::string& key, const std::string& fallback,
                              const std::vector<std::string>& choices) const {
  const std::string v = getString(key, fallback);
  for (const auto& c : choices)
    if (c == v) return v;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  throw InputError(context_ + "." + key, "unknown value '" + v + "' (expected one of: " + list + ")");
}

Eigen::Vector3d Params::getVector3(const std::string& key, const Eigen::Vector3d& fallback) const {
  const YAML::Node n = lookup(key);
  if (!n) return fallback;
  if (!n.IsSequence() || n.size() != 3) throw InputError(context_ + "." + key, "expected [x, y, z]");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    try {
      v[i] = n[i].as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(context_ + "." + key, "expected [x, y, z] of numbers");
    }
    requireFinite(v[i], context_ + "." + key);
  }
  return v;
}

Params Params::child(const std::string& key) const {
  return Params(lookup(key), context_ + "." + key);
}

YAML::Node Params::raw(const std::string& key) const {
  return lookup(key);
}

namespace {

// A mapping key that is not a plain scalar (a null key "? :", a sequence or map as key) cannot
// name a parameter; yaml-cpp's conversion would throw a bare "bad conversion".
std::string keyName(const YAML::Node& key, const std::string& context) {
  if (!key.IsScalar())
    throw InputError(context, "a key is not a plain name (null, list or map used as a key)");
  return key.as<std::string>();
}

}  // namespace

std::vector<std::string> Params::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(keyName(kv.first, context_));
  return out;
}

void Params::finish() const {
  std::string unknown;
  for (const auto& kv : node_) {
    const std::string k = keyName(kv.first, context_);
    if (!used_->count(k)) unknown += (unknown.empty() ? "" : ", ") + k;
  }
  if (!unknown.empty()) throw InputError(context_, "unknown key(s): " + unknown);
}

YAML::Node loadYamlFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (text.find('\0') != std::string::npos) throw InputError(path, "not a text file");
  try {
    YAML::Node node = YAML::Load(text);
    if (!node || node.IsNull()) throw InputError(path, "file is empty");
    return node;
  } catch (const YAML::Exception& e) {
    std::ostringstream os;
    os << "malformed YAML at line " << (e.mark.line + 1) << ": " << e.msg;
    throw InputError(path, os.str());
  }
}

nlohmann::json yamlToJson(const YAML::Node& node) {
  if (!node || node.IsNull()) return nullptr;
  if (node.IsMap()) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& kv : node) out[kv.first.as<std::string>()] = yamlToJson(kv.second);
    return out;
  }
  if (node.IsSequence()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& item : node) out.push_back(yamlToJson(item));
    return out;
  }
  const std::string text = node.Scalar();
  if (text == "true" || text == "false") return text == "true";
  try {
    std::size_t used = 0;
    const double x = std::stod(text, &used);
    if (used == text.size() && std::isfinite(x)) {
      if (text.find_first_of(".eE") == std::string::npos) return static_cast<long long>(x);
      return x;
    }
  } catch (const std::exception&) {
  }
  return text;
}

}  // namespace morphplan
