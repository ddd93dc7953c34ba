// stylefocus info MODEL|SCENE: what was loaded.
#include <cstdio>
#include <filesystem>

#include "cli_util.h"
#include "commands.h"
#include "sf/io/scene_file.h"
#include "sf/scene/load_model.h"

namespace sf::cli {

void addInfoCommand(CLI::App& app, int& exitCode) {
  auto* cmd = app.add_subcommand("info", "Print what a model file (or a scene file's model) contains: counts, bounds, up axis, components, materials");
  cmd->footer(
      "Examples:\n"
      "  stylefocus info house.obj\n"
      "  stylefocus info scene.json           (the scene's model, turned as the scene turns it)\n"
      "  stylefocus info fallingwater.dae --brief\n"
      "  stylefocus info kuka.obj --up z");
  auto path = std::make_shared<std::string>();
  auto brief = std::make_shared<bool>(false);
  auto up = std::make_shared<std::string>();
  cmd->add_option("model", *path, "Model file (anything Assimp reads) or scene file (.json)")->required();
  cmd->add_flag("--brief", *brief, "Counts only, no component list");
  addUpOption(cmd, *up, "Override the file's up axis (inferred for OBJ, PLY, OFF and STL; -z: upside down)");
  cmd->callback([=, &exitCode] {
    if (Status st = applyCommonOptions(); !st.ok()) {
      exitCode = fail(st.error());
      return;
    }
    // A scene file: its model, with the scene's up axis unless --up is given.
    auto file = io::sceneOrModel(*path, scene::parseUpAxis(*up));
    if (!file) {
      exitCode = fail(file.error());
      return;
    }
    const bool isScene = io::isSceneFile(*path);
    scene::LoadOptions opt;
    opt.upAxis = file->up;
    auto s = scene::loadModel(isScene ? file->modelPath().lexically_normal().string() : *path, opt);
    if (!s) {
      exitCode = fail(s.error());
      return;
    }
    for (const auto& w : s->warnings) warn(w);
    if (isScene) std::printf("%s: a scene file; its model:\n", path->c_str());
    std::fputs(scene::describeScene(*s, !*brief).c_str(), stdout);
    exitCode = 0;
  });
}

}  // namespace sf::cli
