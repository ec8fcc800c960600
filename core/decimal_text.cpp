#include "core/decimal_text.h"

#include <cmath>
#include <cstdio>

#include "core/scene.h"

namespace morphplan {

int resolutionDecimals(double resolution) {
  if (!std::isfinite(resolution) || resolution <= 0.0) return 9;
  const std::string text = shortestDecimal(resolution);
  if (text.find_first_of("eE") != std::string::npos) return 9;
  const std::size_t dot = text.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(text.size() - dot - 1);
  return decimals > 9 ? 9 : decimals;
}

std::string decimalAtResolution(double x, double resolution) {
  if (!std::isfinite(x) || !std::isfinite(resolution) || resolution <= 0.0) return shortestDecimal(x);
  const int decimals = resolutionDecimals(resolution);
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, x);
  if (std::abs(std::strtod(buf, nullptr) - x) >= 1e-3 * resolution) return shortestDecimal(x);
  std::string text = buf;
  if (text.find('.') != std::string::npos) {
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
  }
  if (text == "-0") text = "0";
  return text;
}

}  // namespace morphplan
