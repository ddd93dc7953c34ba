# The line passes' shaders (item buffer, priority buffer, strokes: src/backend_gl_lines.cpp).
list(APPEND SF_GL_SHADERS
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/item_fill.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/priority_segment.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/priority_segment.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/line_stroke.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/line_stroke.frag
)
