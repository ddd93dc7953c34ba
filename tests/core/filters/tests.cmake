sf_add_test(NAME test_core_filters LABELS cpu SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/colour_composite_test.cpp)
