#include "sf/base/srgb.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace sf {

float srgbToLinear(std::uint8_t v) {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) {
      const double c = i / 255.0;
      t[static_cast<std::size_t>(i)] = static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
    }
    return t;
  }();
  return table[v];
}

std::uint8_t linearToSrgb(float v) {
  const double y = std::clamp(static_cast<double>(v), 0.0, 1.0);
  const double c = y <= 0.0031308 ? 12.92 * y : 1.055 * std::pow(y, 1 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::lround(c * 255.0));
}

}  // namespace sf
