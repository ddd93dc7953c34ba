# The studio's document and its edits (issue 14): actions, undo, autosave, controls, scripts,
# the file dialog's listing and the recent files, when the UI draws.
list(APPEND SF_CORE_SOURCES
  studio/model_checks.cpp
  studio/model_document.cpp
  studio/model_actions.cpp
  studio/model_actions_scene.cpp
  studio/model_actions_keys.cpp
  studio/model_key_drag.cpp
  studio/model_unkeyed_edits.cpp
  studio/model_actions_image.cpp
  studio/model_history.cpp
  studio/model_autosave.cpp
  studio/model_controls.cpp
  studio/model_script.cpp
  studio/model_file_browser.cpp
  studio/model_frame_pacer.cpp
  studio/model_frame_times.cpp
  studio/model_recent_files.cpp
  studio/model_composition_file.cpp)
