// The backend choice in a build with GL (sf/backends/open_backend.h).
#include "sf/backends/open_backend.h"
#include "sf/gl/backend_gl.h"
#include "sf/gl/context.h"
#include "sf/gl/software_gl.h"

namespace sf::backends {

bool haveGl() { return true; }

Result<Opened> openBackend(Choice choice) {
  if (choice == Choice::Cpu) return Opened{frame::makeCpuBackend(), "cpu: as asked"};
  auto ctx = gl::createHeadlessContext();
  if (!ctx) {
    if (choice == Choice::Gl) return Error{"--backend gl: " + ctx.error().message};
    return Opened{frame::makeCpuBackend(), "auto: no GL context (" + ctx.error().message + "), the CPU"};
  }
  const std::string gpu = (*ctx)->description();
  if (choice == Choice::Auto && gl::currentContextIsSoftware())
    return Opened{frame::makeCpuBackend(), "auto: the GL is a software rasteriser (" + gpu + "), the CPU is faster"};
  SF_ASSIGN(auto backend, gl::makeBackendGL(std::move(*ctx)));
  return Opened{std::move(backend), std::string(choice == Choice::Gl ? "gl: as asked" : "auto: a GPU") + " (" + gpu + ")"};
}

}  // namespace sf::backends
