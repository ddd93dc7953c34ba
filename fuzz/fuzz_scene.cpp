// Scene file text -> sf::io::parseSceneFile, then what a render does with it without a model:
// the style it names (built-in names only, so the run never depends on files outside the build)
// with its "set" overrides applied. Property: a scene that parses saves to JSON that parses again
// to the same JSON ("loaded and saved losslessly", sf/io/scene_file.h).
#include <algorithm>

#include "fuzz_common.h"
#include "sf/frame/frame_setup.h"
#include "sf/io/scene_file.h"
#include "sf/style/style.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sf::fuzz::initOnce();
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto r = sf::io::parseSceneFile(text, "fuzz.scene.json", sf::fuzz::scratchDir());
  if (!r.ok()) {
    if (r.error().message.empty()) sf::fuzz::fail("fuzz_scene", "an error without a message");
    return 0;
  }
  sf::io::SceneFile s = std::move(r).value();
  (void)s.modelPath();
  const std::string saved = sf::io::sceneFileToJson(s);
  auto again = sf::io::parseSceneFile(saved, "saved.scene.json", s.baseDir);
  if (!again.ok()) sf::fuzz::fail("fuzz_scene", "the saved scene does not parse: " + again.error().message + "\n" + saved);
  if (sf::io::sceneFileToJson(*again) != saved)
    sf::fuzz::fail("fuzz_scene", "save -> load -> save changed the scene:\n" + saved + "\n" + sf::io::sceneFileToJson(*again));

  static const std::vector<std::string> builtins = sf::style::builtinStyleNames();
  if (std::find(builtins.begin(), builtins.end(), s.style) == builtins.end()) s.style = "ink-wash";
  auto st = sf::frame::resolveStyle(s, sf::frame::Overrides{});
  if (st.ok()) {
    auto back = sf::style::parseStyle(sf::style::styleToJson(*st), "resolved.style.json");
    if (!back.ok()) sf::fuzz::fail("fuzz_scene", "a resolved style does not save and load: " + back.error().message);
  }
  return 0;
}
