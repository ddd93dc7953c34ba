// Screenshots (issue 14): the window's back buffer, read after the frame is drawn, as a PNG
// through the project's own image writer (atomic, like every output).
#include <vector>

#include <epoxy/gl.h>
#include <opencv2/core.hpp>

#include "sf/io/image_io.h"
#include "studio_app.h"

namespace sf::studio_app {

Status saveWindowPng(const std::filesystem::path& path, int width, int height) {
  if (width <= 0 || height <= 0) return Error{path.string() + ": the window has no size"};
  cv::Mat rgb(height, width, CV_8UC3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_BGR, GL_UNSIGNED_BYTE, rgb.data);
  cv::Mat flipped;
  cv::flip(rgb, flipped, 0);  // GL's first row is the bottom one
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  return io::writeImage(path, flipped);
}

}  // namespace sf::studio_app
