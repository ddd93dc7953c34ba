# stylefocus-studio under Xvfb (issue 14, "What it must show" 1-3): scripted sessions replayed
# through the UI's own handlers, their saved scene, exported image and restored session checked.
# Each needs xvfb-run (and Mesa); without it the test skips (exit 77) saying so. They hold one lock:
# two `xvfb-run -a` started together can pick the same display number, and one then fails.
if(TARGET stylefocus-studio)
  add_executable(studio_check ${CMAKE_CURRENT_LIST_DIR}/studio_check.cpp)
  target_link_libraries(studio_check PRIVATE sf::core sf::warnings)
  foreach(t ScriptedSceneSession ScriptedImageSession KillAndRestore BadInput UnsavedPrompt ReplayedDrags UnkeyedEdits PredictedGaze)
    string(REGEX REPLACE "([a-z])([A-Z])" "\\1_\\2" snake ${t})
    string(TOLOWER ${snake} snake)
    add_test(NAME studio.${t}
      COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/${snake}.sh $<TARGET_FILE:stylefocus-studio> $<TARGET_FILE:stylefocus>
              $<TARGET_FILE:studio_check> ${CMAKE_CURRENT_LIST_DIR}/data ${CMAKE_BINARY_DIR}/test-output/studio_${snake})
    set_tests_properties(studio.${t} PROPERTIES LABELS "gl;studio" SKIP_RETURN_CODE 77 TIMEOUT 600 RESOURCE_LOCK xvfb
      ENVIRONMENT "STYLEFOCUS_CACHE=${CMAKE_BINARY_DIR}/test-cache")
  endforeach()
endif()
