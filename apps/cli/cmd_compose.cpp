#include "commands.h"
#include "cli_util.h"

namespace sf::cli {
void addComposeCommand(CLI::App& app, int& exitCode) {
  auto* cmd = app.add_subcommand("compose", "(under construction)");
  cmd->callback([&exitCode] { exitCode = fail("'compose' is under construction"); });
}
}  // namespace sf::cli
