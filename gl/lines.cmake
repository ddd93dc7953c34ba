# Lines (issue 3, GL half): item buffer, priority buffer, strokes, and the whole stylized frame.
list(APPEND SF_GL_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/line_renderer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/frame_renderer.cpp
)
list(APPEND SF_GL_SHADERS
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/item_fill.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/item_line.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/item_line.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/priority_segment.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/priority_segment.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/line_stroke.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/line_stroke.frag
)
