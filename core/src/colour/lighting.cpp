#include "sf/colour/lighting.h"

namespace sf::colour {

Lighting lightingFor(const style::Style& st, const scene::Camera& cam) {
  const glm::vec3 fwd = cam.viewDir();
  const glm::vec3 r = glm::normalize(glm::cross(fwd, cam.up));
  const glm::vec3 u = glm::cross(r, fwd);
  const float az = glm::radians(st.lightAzimuthDeg), el = glm::radians(st.lightElevationDeg);
  Lighting L;
  L.eye = cam.eye;
  L.towardsLight = glm::normalize(-fwd * std::cos(el) * std::cos(az) + r * std::cos(el) * std::sin(az) + u * std::sin(el));
  L.ambient = st.ambient;
  L.key = st.keyIntensity;
  L.quantize = st.quantize;
  return L;
}

}  // namespace sf::colour
