#include "commands.h"
#include "cli_util.h"

namespace sf::cli {
void addRenderCommand(CLI::App& app, int& exitCode) {
  auto* cmd = app.add_subcommand("render", "(under construction)");
  cmd->callback([&exitCode] { exitCode = fail("'render' is under construction"); });
}
}  // namespace sf::cli
