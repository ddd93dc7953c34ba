// Load options for the scene tests: no processed-scene cache, so that each test imports.
#pragma once

#include "sf/scene/load_model.h"

namespace sf::test {

inline scene::LoadOptions noCache() {
  scene::LoadOptions o;
  o.useCache = false;
  return o;
}

}  // namespace sf::test
