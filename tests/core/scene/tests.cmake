sf_add_test(NAME test_core_scene LABELS cpu SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/load_model_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/missing_materials_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/camera_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_precheck_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/import_isolated_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_cache_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/up_axis_inference_test.cpp)
