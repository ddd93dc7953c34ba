# The `stylefocus` executable: a thin main over the library, one file per subcommand.
add_executable(stylefocus
  main.cpp
  cli_util.cpp
  cmd_info.cpp
  cmd_params.cpp
  cmd_render.cpp
  cmd_compose.cpp
  cmd_pull.cpp
  cmd_encode.cpp
  cmd_coherence.cpp
  cmd_study.cpp
  cmd_evaluate.cpp
  study_report.cpp
  pull_args.cpp
)
target_link_libraries(stylefocus PRIVATE sf::core sf::backends CLI11::CLI11 sf::warnings)
target_compile_features(stylefocus PRIVATE cxx_std_20)
