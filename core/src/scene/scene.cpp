#include "sf/scene/scene.h"

namespace sf::scene {

const char* upAxisName(UpAxis a) {
  switch (a) {
    case UpAxis::Y: return "+Y";
    case UpAxis::Z: return "+Z";
    case UpAxis::X: return "+X";
    case UpAxis::NegY: return "-Y";
    case UpAxis::NegZ: return "-Z";
    case UpAxis::NegX: return "-X";
  }
  return "?";
}

std::optional<UpAxis> parseUpAxis(std::string_view text) {
  bool negative = false;
  if (text.size() == 2 && (text[0] == '+' || text[0] == '-')) {
    negative = text[0] == '-';
    text.remove_prefix(1);
  }
  if (text.size() != 1) return std::nullopt;
  switch (text[0]) {
    case 'x': case 'X': return negative ? UpAxis::NegX : UpAxis::X;
    case 'y': case 'Y': return negative ? UpAxis::NegY : UpAxis::Y;
    case 'z': case 'Z': return negative ? UpAxis::NegZ : UpAxis::Z;
  }
  return std::nullopt;
}

}  // namespace sf::scene
