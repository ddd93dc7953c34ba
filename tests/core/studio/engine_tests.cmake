# The studio's engine (issue 14): the render worker and background jobs, the viewport's setup and
# orbit camera, image mode's compose job (equal to `stylefocus compose`, which the test runs).
sf_add_test(NAME test_core_studio_engine LABELS cpu SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/engine_worker_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/engine_bands_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/engine_model_loader_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/engine_view_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/engine_key_at_playhead_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/engine_image_job_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/engine_image_preview_test.cpp)
if(TARGET stylefocus)
  add_dependencies(test_core_studio_engine stylefocus)
  target_compile_definitions(test_core_studio_engine PRIVATE SF_STYLEFOCUS_EXE="$<TARGET_FILE:stylefocus>")
endif()
