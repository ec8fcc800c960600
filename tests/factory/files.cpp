#include "tests/factory/files.h"

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace morphplan::test {

std::string sourcePath(const std::string& relative) {
  return std::string(MORPHPLAN_SOURCE_DIR) + "/" + relative;
}

std::string geb079Path() {
  return sourcePath("configs/maps/geb079.bt");
}

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

std::string writeUnhurriedPipeline(const std::string& shippedName, const std::string& outPath) {
  const std::string yaml = readBytes(sourcePath("configs/pipelines/" + shippedName));
  static const std::regex budgets("time_budget_s: \\{[^}]*\\}");
  if (std::distance(std::sregex_iterator(yaml.begin(), yaml.end(), budgets), std::sregex_iterator()) != 1)
    return "";
  writeBytes(outPath, std::regex_replace(yaml, budgets,
                                         "time_budget_s: {frontend: 60.0, optimizer: 60.0, total: 180.0}"));
  return outPath;
}

std::string scratchDir(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(MORPHPLAN_BINARY_DIR) / "test_scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

}  // namespace morphplan::test
