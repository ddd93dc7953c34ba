sf_add_test(NAME test_core_scene LABELS cpu SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/load_model_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/camera_test.cpp)
