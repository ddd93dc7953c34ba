# Issue 14: the studio's parts without a window (the action log, undo, autosave, controls from
# the tables, scripts; the render worker, the viewport's setup, the compose job).
include(${CMAKE_CURRENT_LIST_DIR}/model_tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_LIST_DIR}/engine_tests.cmake OPTIONAL)
