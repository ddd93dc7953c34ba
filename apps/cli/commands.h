// Each subcommand registers itself on the app; its callback stores the exit code.
#pragma once

#include <CLI/CLI.hpp>

namespace sf::cli {

void addInfoCommand(CLI::App& app, int& exitCode);
void addParamsCommand(CLI::App& app, int& exitCode);
void addRenderCommand(CLI::App& app, int& exitCode);
void addComposeCommand(CLI::App& app, int& exitCode);
void addPullCommand(CLI::App& app, int& exitCode);
void addEncodeCommand(CLI::App& app, int& exitCode);
void addCoherenceCommand(CLI::App& app, int& exitCode);
void addStudyCommand(CLI::App& app, int& exitCode);
void addEvaluateCommand(CLI::App& app, int& exitCode);

}  // namespace sf::cli
