// Model import through the project's loader, sf::scene::loadModel (Assimp underneath).
//   byte 0: bits 0-6 pick the extension (the list below), bit 7 turns texture loading on
//   rest: the model file, written to a scratch file of that extension
// The processed-scene cache is off (LoadOptions::useCache = false), so every run imports.
//
// Import runs Assimp in a forked child with limits (LoadOptions::isolate, import_isolated.h): a
// crash in the child would not reach libFuzzer and a fork per input is slow, so the harness asks
// for the in-process path (the member is detected at compile time, so the harness builds with and
// without it). The pre-checks (model_precheck.h) run on both paths, so what crashes here got past
// them and would, in the CLI, be caught only by the child process. SF_FUZZ_MODEL_ISOLATE=1 keeps
// the child (to check that backstop itself: slow, and crashes there are Errors, not findings).
#include <array>
#include <cmath>

#include "fuzz_common.h"
#include "sf/scene/load_model.h"

namespace {
template <class O>
void preferInProcess(O& o) {
  if constexpr (requires { o.inProcess = true; }) o.inProcess = true;
  else if constexpr (requires { o.isolate = false; }) o.isolate = false;
  else if constexpr (requires { o.isolated = false; }) o.isolated = false;
  else if constexpr (requires { o.subprocess = false; }) o.subprocess = false;
  else if constexpr (requires { o.useSubprocess = false; }) o.useSubprocess = false;
  else if constexpr (requires { o.sandbox = false; }) o.sandbox = false;
  else if constexpr (requires { o.fork = false; }) o.fork = false;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sf::fuzz::initOnce();
  if (size < 1) return 0;
  static constexpr std::array<const char*, 9> exts{".obj", ".ply", ".off", ".stl", ".gltf",
                                                   ".glb", ".dae", ".fbx", ".3ds"};
  const char* ext = exts[(data[0] & 0x7f) % exts.size()];
  auto path = sf::fuzz::writeScratch("model", ext, data + 1, size - 1);
  sf::scene::LoadOptions opt;
  opt.useCache = false;
  opt.loadTextures = (data[0] & 0x80) != 0;
  static const bool isolated = [] {
    const char* e = std::getenv("SF_FUZZ_MODEL_ISOLATE");
    return e && *e == '1';
  }();
  if (!isolated) preferInProcess(opt);
  auto r = sf::scene::loadModel(path, opt);
  if (!r.ok()) {
    if (r.error().message.empty()) sf::fuzz::fail("fuzz_model", "an error without a message");
    return 0;
  }
  (void)sf::scene::describeScene(*r, true);
  return 0;
}
