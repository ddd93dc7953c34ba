// The parts of sf/frame/backend.h that are the same on every backend.
#include "sf/frame/backend.h"
#include "sf/frame/frame_spec.h"

namespace sf::frame {

glm::mat4 View::viewProjection() const {
  return camera.projection(static_cast<float>(width) / static_cast<float>(height)) * camera.view();
}

bool View::operator==(const View& o) const {
  const scene::Camera &a = camera, &b = o.camera;
  return width == o.width && height == o.height && samples == o.samples && a.eye == b.eye && a.target == b.target &&
         a.up == b.up && a.fovYDeg == b.fovYDeg && a.nearPlane == b.nearPlane && a.farPlane == b.farPlane;
}

const lines::ScreenSamples& LineResult::samples() const {
  static const lines::ScreenSamples none;
  return samplesShared ? *samplesShared : none;
}

lines::IdImageView IdBuffer::view() const {
  if (!bottomUp) return lines::viewOf(ids);
  return lines::viewOf(std::span<const std::uint32_t>(reinterpret_cast<const std::uint32_t*>(ids.data), ids.total()),
                       ids.cols, ids.rows, true);
}

cv::Mat IdBuffer::topDown() const {
  if (!bottomUp) return ids;
  cv::Mat m;
  cv::flip(ids, m, 0);
  return m;
}

}  // namespace sf::frame
