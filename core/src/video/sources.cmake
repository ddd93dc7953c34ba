list(APPEND SF_CORE_SOURCES
  video/remux.cpp
  video/video_compose.cpp
)
