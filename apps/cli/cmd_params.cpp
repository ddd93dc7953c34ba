#include "commands.h"
#include "cli_util.h"

namespace sf::cli {
void addParamsCommand(CLI::App& app, int& exitCode) {
  auto* cmd = app.add_subcommand("params", "(under construction)");
  cmd->callback([&exitCode] { exitCode = fail("'params' is under construction"); });
}
}  // namespace sf::cli
