#include "tests/grid/reference_file.h"

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "core/errors.h"

namespace morphplan::test {

ReferenceFile loadReferenceFile(const std::string& path) {
  ReferenceFile file;
  if (!std::filesystem::exists(path)) return file;
  try {
    const YAML::Node root = YAML::LoadFile(path);
    if (root["tolerance"]) {
      file.relativeTolerance = root["tolerance"]["relative"].as<double>();
      file.absoluteTolerance = root["tolerance"]["absolute"].as<double>();
    }
    for (const auto& kv : root["combinations"]) {
      ReferenceEntry e;
      const YAML::Node& n = kv.second;
      e.expect = n["expect"].as<std::string>();
      if (n["reason"]) e.reason = n["reason"].as<std::string>();
      if (n["observed"]) e.observed = n["observed"].as<std::string>();
      if (n["attempts"]) e.attempts = n["attempts"].as<int>();
      for (const auto& m : n["metrics"]) e.metrics[m.first.as<std::string>()] = m.second.as<double>();
      file.entries[kv.first.as<std::string>()] = e;
    }
  } catch (const YAML::Exception& ex) {
    throw InputError(path, ex.what());
  }
  return file;
}

namespace {

/** Shortest decimal that reads back as the same double. */
std::string exact(double x) {
  for (int digits = 6; digits <= 17; ++digits) {
    std::ostringstream os;
    os << std::setprecision(digits) << x;
    if (std::stod(os.str()) == x) return os.str();
  }
  return std::to_string(x);
}

}  // namespace

void saveReferenceFile(const std::string& path, const ReferenceFile& file) {
  YAML::Emitter out;
  out << YAML::Comment(
             "Reference outcomes of the plan grid (tests/grid/test_plan_grid.cpp), one per registered\n"
             "front-end/optimizer/scene preset/radius mode. Written by\n  " +
             regenerateCommand() +
             "\nand reviewed in the diff. An expected failure needs a `reason:` written by a person.\n"
             "Every run is seeded and ended by work limits, so one build reproduces these bit for bit; the\n"
             "tolerance only absorbs last-digit differences between compilers and CPUs.")
      << YAML::Newline;
  out << YAML::BeginMap;
  out << YAML::Key << "tolerance" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "relative"
      << YAML::Value << exact(file.relativeTolerance) << YAML::Key << "absolute" << YAML::Value
      << exact(file.absoluteTolerance) << YAML::EndMap;
  out << YAML::Key << "combinations" << YAML::Value << YAML::BeginMap;
  for (const auto& [key, e] : file.entries) {
    out << YAML::Key << key << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "expect" << YAML::Value << e.expect;
    if (!e.reason.empty()) out << YAML::Key << "reason" << YAML::Value << e.reason;
    if (!e.observed.empty()) out << YAML::Key << "observed" << YAML::Value << e.observed;
    out << YAML::Key << "attempts" << YAML::Value << e.attempts;
    if (!e.metrics.empty()) {
      out << YAML::Key << "metrics" << YAML::Value << YAML::BeginMap;
      for (const auto& [name, value] : e.metrics) out << YAML::Key << name << YAML::Value << exact(value);
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap << YAML::EndMap;
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    f << out.c_str() << "\n";
  }
  std::filesystem::rename(tmp, path);
}

bool referenceUpdateRequested() {
  const char* v = std::getenv("MORPHPLAN_UPDATE_REFERENCES");
  return v && std::string(v) == "1";
}

std::string regenerateCommand() {
  return "MORPHPLAN_UPDATE_REFERENCES=1 build/tests/grid/test_grid --gtest_filter='Registered/PlanGrid.*'";
}

void mergeObserved(ReferenceFile& file, const std::map<std::string, ReferenceEntry>& observed) {
  for (const auto& [key, entry] : observed) {
    ReferenceEntry merged = entry;
    const auto old = file.entries.find(key);
    if (old != file.entries.end() && old->second.expect == entry.expect) merged.reason = old->second.reason;
    file.entries[key] = merged;
  }
}

}  // namespace morphplan::test
