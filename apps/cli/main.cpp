// stylefocus — stylized focus for 3D models and importance-driven composition of styles.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli_util.h"
#include "commands.h"
#include "sf/base/allocator.h"
#include "sf/base/strings.h"

namespace {

constexpr const char* kOverview =
    "stylefocus: direct a viewer's gaze with stylization.\n"
    "\n"
    "usage: stylefocus <command> [options]      stylefocus help <command>\n"
    "\n"
    "commands:\n"
    "  render   stylized-focus renders of 3D models (Cole et al. 2006)\n"
    "  compose  importance-driven composition of styles for photos and video (Chen et al.)\n"
    "  pull     a stylized focus pull (keyframes) as a video or image sequence\n"
    "  encode   a numbered PNG sequence (a pull's shards) as one video\n"
    "  coherence  the temporal coherence of a pull's lines, measured\n"
    "  study    the stimuli of the paper's eye-tracking study for a scene (Cole et al. 2006, 4.1)\n"
    "  evaluate   whether emphasis drew the eye: E_f from fixation logs, or a proxy viewer\n"
    "  info     what a model file contains\n"
    "  params   every style parameter, with range, unit and help\n"
    "\n"
    "`stylefocus <command> --help` lists a command's options, with examples.\n";

// `stylefocus help [CMD]` and `stylefocus CMD help` are spelled as CLI11's --help.
std::vector<std::string> normaliseHelp(int argc, char** argv, bool& overview) {
  std::vector<std::string> args(argv, argv + argc);
  overview = args.size() == 1 || (args.size() == 2 && (args[1] == "help" || args[1] == "-h" || args[1] == "--help"));
  if (args.size() >= 3 && args[1] == "help") args = {args[0], args[2], "--help"};
  else if (args.size() == 3 && args[2] == "help") args = {args[0], args[1], "--help"};
  return args;
}

// CLI11's messages can span lines and have no prefix: one line, ours, naming the command.
int parseError(const CLI::App& app, const CLI::ParseError& e) {
  std::string msg = e.what();
  for (char& c : msg)
    if (c == '\n' || c == '\r') c = ' ';
  while (!msg.empty() && msg.back() == ' ') msg.pop_back();
  std::string cmd;
  for (const auto* sub : app.get_subcommands()) cmd = sub->get_name();
  std::fprintf(stderr, "stylefocus: error: %s%s (see `stylefocus %s--help`)\n", cmd.empty() ? "" : (cmd + ": ").c_str(),
               msg.c_str(), cmd.empty() ? "" : (cmd + " ").c_str());
  return 2;
}

int run(int argc, char** argv) {
  bool overview = false;
  std::vector<std::string> args = normaliseHelp(argc, argv, overview);
  if (overview) {
    std::fputs(kOverview, stdout);
    return 0;
  }
  CLI::App app{kOverview, "stylefocus"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "stylefocus 0.1.0");
  int exitCode = 0;
  sf::cli::addRenderCommand(app, exitCode);
  sf::cli::addComposeCommand(app, exitCode);
  sf::cli::addPullCommand(app, exitCode);
  sf::cli::addEncodeCommand(app, exitCode);
  sf::cli::addCoherenceCommand(app, exitCode);
  sf::cli::addStudyCommand(app, exitCode);
  sf::cli::addEvaluateCommand(app, exitCode);
  sf::cli::addInfoCommand(app, exitCode);
  sf::cli::addParamsCommand(app, exitCode);
  for (auto* sub : app.get_subcommands({})) sf::cli::addCommonOptions(sub);
  // An unknown first word is a mistyped command, not a stray argument.
  if (args.size() >= 2 && !args[1].empty() && args[1][0] != '-') {
    std::vector<std::string> names;
    for (const auto* sub : app.get_subcommands({})) names.push_back(sub->get_name());
    if (std::find(names.begin(), names.end(), args[1]) == names.end()) {
      auto near = sf::nearestWord(args[1], names);
      std::string all;
      for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
      std::fprintf(stderr, "stylefocus: error: unknown command \"%s\"%s (commands: %s)\n", args[1].c_str(),
                   near ? (": did you mean \"" + *near + "\"?").c_str() : "", all.c_str());
      return 2;
    }
  }
  std::vector<char*> cargs;
  for (auto& a : args) cargs.push_back(a.data());
  try {
    app.parse(static_cast<int>(cargs.size()), cargs.data());
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return parseError(app, e);
  }
  return exitCode;
}

}  // namespace

int main(int argc, char** argv) {
  sf::tuneAllocatorForFrames();
  // The library reports bad input as values (sf::Result); an exception reaching here is a bug or
  // exhaustion, still reported as one line rather than an abort.
  try {
    return run(argc, argv);
  } catch (const std::bad_alloc&) {
    std::fputs("stylefocus: error: out of memory (try a smaller --size, or see --memory-limit)\n", stderr);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stylefocus: error: internal error: %s (please report it)\n", e.what());
  } catch (...) {
    std::fputs("stylefocus: error: internal error (please report it)\n", stderr);
  }
  return 70;
}
