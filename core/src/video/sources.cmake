list(APPEND SF_CORE_SOURCES
  video/encoder.cpp
  video/probe_streams.cpp
  video/video_compose.cpp
)
