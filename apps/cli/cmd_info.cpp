#include "commands.h"
#include "cli_util.h"

namespace sf::cli {
void addInfoCommand(CLI::App& app, int& exitCode) {
  auto* cmd = app.add_subcommand("info", "(under construction)");
  cmd->callback([&exitCode] { exitCode = fail("'info' is under construction"); });
}
}  // namespace sf::cli
