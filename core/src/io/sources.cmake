list(APPEND SF_CORE_SOURCES
  io/image_io.cpp
  io/scene_file.cpp
)
