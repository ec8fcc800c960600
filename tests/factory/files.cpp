#include "tests/factory/files.h"

#include <filesystem>
#include <fstream>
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

std::string scratchDir(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(MORPHPLAN_BINARY_DIR) / "test_scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

}  // namespace morphplan::test
