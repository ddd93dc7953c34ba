sf_add_test(NAME test_core_studio_model LABELS cpu SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/model_document_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_actions_scene_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_actions_image_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_actions_errors_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_history_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_key_drag_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_unkeyed_edits_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_autosave_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_controls_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_script_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_file_browser_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_frame_pacer_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_frame_times_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_recent_files_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_composition_file_test.cpp)
