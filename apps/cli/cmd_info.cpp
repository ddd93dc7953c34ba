// stylefocus info MODEL: what was loaded.
#include <cstdio>

#include "cli_util.h"
#include "commands.h"
#include "sf/scene/load_model.h"

namespace sf::cli {

void addInfoCommand(CLI::App& app, int& exitCode) {
  auto* cmd = app.add_subcommand("info", "Print what a model file contains: counts, bounds, up axis, components, materials");
  cmd->footer(
      "Examples:\n"
      "  stylefocus info house.obj\n"
      "  stylefocus info fallingwater.dae --brief\n"
      "  stylefocus info kuka.obj --up z");
  auto path = std::make_shared<std::string>();
  auto brief = std::make_shared<bool>(false);
  auto up = std::make_shared<std::string>();
  cmd->add_option("model", *path, "Model file (anything Assimp reads)")->required();
  cmd->add_flag("--brief", *brief, "Counts only, no component list");
  addUpOption(cmd, *up, "Override the file's up axis (inferred for OBJ, PLY, OFF and STL; -z: upside down)");
  cmd->callback([=, &exitCode] {
    if (Status st = applyCommonOptions(); !st.ok()) {
      exitCode = fail(st.error());
      return;
    }
    scene::LoadOptions opt;
    opt.upAxis = scene::parseUpAxis(*up);
    auto s = scene::loadModel(*path, opt);
    if (!s) {
      exitCode = fail(s.error());
      return;
    }
    for (const auto& w : s->warnings) warn(w);
    std::fputs(scene::describeScene(*s, !*brief).c_str(), stdout);
    exitCode = 0;
  });
}

}  // namespace sf::cli
