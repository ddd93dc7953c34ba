list(APPEND SF_CORE_SOURCES
  video/encoder.cpp
  video/remux.cpp
  video/video_compose.cpp
)
