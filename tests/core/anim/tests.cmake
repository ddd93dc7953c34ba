# Issue 13: the focus pull — keyframes, the timeline, the frame loop's determinism under any split.
sf_add_test(NAME test_core_anim LABELS cpu SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/timeline_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/temporal_visibility_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/coherence_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pull_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pull_scene_test.cpp)
