list(APPEND SF_CORE_SOURCES
  io/focus_json.cpp
  io/image_io.cpp
  io/image_convert.cpp
  io/image_read.cpp
  io/output_set.cpp
  io/view_text.cpp
  io/scene_file.cpp
  io/scene_keyframes.cpp
  io/svg_lines.cpp
)
