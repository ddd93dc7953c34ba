// The one place a frame backend is chosen (sf/frame/backend.h), once, when it is made:
//   auto — the GL backend on a GPU; the CPU backend where the GL is a software rasteriser
//          (Mesa llvmpipe, where core's rasterisers are the faster) or no GL context can be made,
//          or where this build has no GL at all (SF_WITH_GL=OFF);
//   cpu  — the CPU backend;
//   gl   — the GL backend, or an error saying why there is none.
// Every command and test that renders asks here; nothing later asks which one it got.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "sf/base/result.h"
#include "sf/frame/backend.h"

namespace sf::backends {

enum class Choice { Auto, Cpu, Gl };

// "auto" | "cpu" | "gl".
Result<Choice> parseChoice(std::string_view text);

struct Opened {
  std::unique_ptr<frame::Backend> backend;
  std::string why;  // for --verbose: what was chosen and why
};
Result<Opened> openBackend(Choice choice = Choice::Auto);

// This build has the GL backend.
bool haveGl();

}  // namespace sf::backends
