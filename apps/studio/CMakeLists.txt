# stylefocus-studio (issue 14): the GLFW + Dear ImGui + OpenGL adapter over sf::core's studio
# model (sf/studio/*). Only GLFW, ImGui and GL drawing live here. Built only with SF_WITH_GL.
find_package(glfw3 3.3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_executable(stylefocus-studio
  main.cpp
  platform_frame.cpp
  studio_app.cpp
  viewport.cpp
  param_panel.cpp
  file_dialog.cpp
  help_panel.cpp
  style_panel.cpp
  timeline_panel.cpp
  image_mode.cpp
  notifications.cpp
  script_player.cpp
  screenshot.cpp
)
target_link_libraries(stylefocus-studio PRIVATE sf::core sf::backends glfw PkgConfig::IMGUI
                      PkgConfig::EPOXY CLI11::CLI11 sf::warnings)
target_compile_features(stylefocus-studio PRIVATE cxx_std_20)
