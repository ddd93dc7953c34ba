list(APPEND SF_CORE_SOURCES
  video/encoder.cpp
  video/frame_reader.cpp
  video/probe_streams.cpp
  video/temporal.cpp
  video/video_compose.cpp
)
