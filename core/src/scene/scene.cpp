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

}  // namespace sf::scene
