// FFmpeg's error codes as text (private to core/src/video).
#pragma once

#include <string>

extern "C" {
#include <libavutil/error.h>
}

namespace sf::video {

inline std::string avError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

}  // namespace sf::video
