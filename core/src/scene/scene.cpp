#include "sf/scene/scene.h"

namespace sf::scene {

const char* upAxisName(UpAxis a) {
  switch (a) {
    case UpAxis::Y: return "Y";
    case UpAxis::Z: return "Z";
    case UpAxis::X: return "X";
  }
  return "?";
}

std::optional<UpAxis> parseUpAxis(std::string_view text) {
  if (text.size() != 1) return std::nullopt;
  switch (text[0]) {
    case 'x': case 'X': return UpAxis::X;
    case 'y': case 'Y': return UpAxis::Y;
    case 'z': case 'Z': return UpAxis::Z;
  }
  return std::nullopt;
}

}  // namespace sf::scene
