sf_add_test(NAME test_core_focus LABELS cpu SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/cross_fade_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/parse_focus_test.cpp)
