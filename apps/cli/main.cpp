// stylefocus — stylized focus for 3D models and importance-driven composition of styles.
#include <CLI/CLI.hpp>

#include "commands.h"
#include "sf/base/allocator.h"

int main(int argc, char** argv) {
  sf::tuneAllocatorForFrames();
  CLI::App app{
      "stylefocus: direct a viewer's gaze with stylization.\n"
      "  render   stylized-focus renders of 3D models (Cole et al. 2006)\n"
      "  compose  importance-driven composition of styles for photos and video (Chen et al.)\n"
      "  info     what a model file contains\n"
      "  params   every style parameter, with range, unit and help",
      "stylefocus"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "stylefocus 0.1.0");
  int exitCode = 0;
  sf::cli::addRenderCommand(app, exitCode);
  sf::cli::addComposeCommand(app, exitCode);
  sf::cli::addInfoCommand(app, exitCode);
  sf::cli::addParamsCommand(app, exitCode);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return exitCode;
}
