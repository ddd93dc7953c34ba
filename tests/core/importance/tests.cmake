sf_add_test(NAME test_core_importance LABELS cpu SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/gradients_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/refine_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/saliency_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hostile_map_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/map_io_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importance_spec_test.cpp)
