sf_add_test(NAME test_core_frame LABELS cpu SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/frame_setup_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/live_renderer_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/nearest_pick_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/palette_render_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/resolved_scene_test.cpp)
# The line passes' density and priority through the one frame, on the CPU backend.
sf_add_test(NAME test_core_frame_lines LABELS cpu SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/line_density_test.cpp)
# Issue 11 item 2: the de-emphasised context keeps its outline (shared models; skips without them).
sf_add_test(NAME test_core_frame_context LABELS cpu SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/context_legibility_test.cpp)
# Issue 11 item 6: the built-in styles differ from each other and each shows its emphasis.
sf_add_test(NAME test_core_frame_styles LABELS cpu SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/builtin_styles_test.cpp)
