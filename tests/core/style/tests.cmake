sf_add_test(NAME test_core_style LABELS cpu SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/style_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/style_params_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hostile_style_test.cpp)
