// `scene info` prints coordinates to the map's precision (decimalAtResolution): grid values lose
// only their floating-point noise, values off the grid keep every digit they have.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "core/decimal_text.h"
#include "core/scene.h"

namespace {

namespace fs = std::filesystem;

int decimalsOf(const std::string& text) {
  const std::size_t dot = text.find('.');
  return dot == std::string::npos ? 0 : static_cast<int>(text.size() - dot - 1);
}

TEST(DecimalAtResolution, ResolutionDecimalsAsWritten) {
  EXPECT_EQ(morphplan::resolutionDecimals(0.08), 2);
  EXPECT_EQ(morphplan::resolutionDecimals(0.1), 1);
  EXPECT_EQ(morphplan::resolutionDecimals(0.125), 3);
  EXPECT_EQ(morphplan::resolutionDecimals(1.0), 0);
  EXPECT_EQ(morphplan::resolutionDecimals(2.5), 1);
}

TEST(DecimalAtResolution, GridValuesPrintWithTheResolutionsDecimalsAndReadBackClose) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> cells(-5000, 5000);
  for (const double res : {0.08, 0.1, 0.05, 0.125, 0.2}) {
    for (int trial = 0; trial < 2000; ++trial) {
      const int k = cells(rng);
      // Accumulated like an octree's metric bounds: k voxels from 0, with rounding noise.
      const double x = k * res + (trial % 3 - 1) * 1e-12;
      const std::string text = morphplan::decimalAtResolution(x, res);
      EXPECT_LE(decimalsOf(text), morphplan::resolutionDecimals(res)) << x << " -> " << text;
      EXPECT_NEAR(std::stod(text), x, 1e-9) << x << " -> " << text;
      EXPECT_EQ(text.find_first_of("eE"), std::string::npos) << text;
      if (text.size() > 1 && text.find('.') != std::string::npos) {
        EXPECT_NE(text.back(), '0') << text;
      }
      EXPECT_NE(text, "-0");
    }
  }
  EXPECT_EQ(morphplan::decimalAtResolution(-7.5200000000000005, 0.08), "-7.52");
  EXPECT_EQ(morphplan::decimalAtResolution(-0.0000000001, 0.1), "0");
}

TEST(DecimalAtResolution, ValuesOffTheGridKeepTheirDigits) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const double x = u(rng), res = 0.1;
    const std::string text = morphplan::decimalAtResolution(x, res);
    // Either the rounding moved x by under a thousandth of a voxel, or x is printed exactly.
    const double back = std::stod(text);
    EXPECT_TRUE(std::abs(back - x) < 1e-3 * res) << x << " -> " << text;
    if (std::abs(std::round(x * 10.0) / 10.0 - x) >= 1e-3 * res) {
      EXPECT_EQ(back, x) << text;
    }
  }
  EXPECT_EQ(morphplan::decimalAtResolution(0.05, 0.1), "0.05");
  EXPECT_EQ(morphplan::decimalAtResolution(0.211, 0.08), "0.211");
}

std::string cliOut(const std::string& args) {
  const fs::path out = fs::path(MORPHPLAN_BINARY_DIR) / ("scene_info_rounding_" + std::to_string(::getpid()));
  const std::string cmd =
      std::string("'") + MORPHPLAN_CLI_PATH + "' " + args + " > '" + out.string() + "' 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << args;
  std::ifstream in(out);
  std::ostringstream os;
  os << in.rdbuf();
  fs::remove(out);
  return os.str();
}

TEST(SceneInfoRounding, Geb079BoundsAtTheMapsPrecisionAndWithinNoiseOfTheTruth) {
  const std::string map = std::string(MORPHPLAN_SOURCE_DIR) + "/configs/maps/geb079.bt";
  const morphplan::ScenePtr scene = morphplan::loadScene(map);
  for (const auto& [field, truth] :
       {std::pair{"bounds_min", scene->bounds.min}, std::pair{"bounds_max", scene->bounds.max}}) {
    std::string text = cliOut("scene info '" + map + "' --field " + field);
    ASSERT_FALSE(text.empty());
    text.pop_back();  // newline
    std::stringstream items(text);
    int k = 0;
    for (std::string item; std::getline(items, item, ','); ++k) {
      ASSERT_LT(k, 3) << text;
      EXPECT_LE(decimalsOf(item), 2) << field << ": " << text;
      EXPECT_NEAR(std::stod(item), truth[k], 1e-9) << field << ": " << text;
    }
    EXPECT_EQ(k, 3) << text;
  }
  // The summary uses the same text.
  const std::string summary = cliOut("scene info '" + map + "'");
  EXPECT_EQ(summary.find("00000"), std::string::npos) << summary;
  EXPECT_EQ(summary.find("99999"), std::string::npos) << summary;
}

}  // namespace
