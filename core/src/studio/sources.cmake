# stylefocus-studio's parts that are neither GL nor ImGui (issue 14): the document and its
# actions, undo, autosave, the controls derived from the parameter tables, scripts (model_*),
# and the render worker and viewport setup (engine_*).
include(${CMAKE_CURRENT_LIST_DIR}/model_sources.cmake OPTIONAL)
include(${CMAKE_CURRENT_LIST_DIR}/engine_sources.cmake OPTIONAL)
