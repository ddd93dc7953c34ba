// The backend choice in a build without GL (SF_WITH_GL=OFF, sf/backends/open_backend.h).
#include "sf/backends/open_backend.h"

namespace sf::backends {

bool haveGl() { return false; }

Result<Opened> openBackend(Choice choice) {
  if (choice == Choice::Gl) return Error{"--backend gl: this build has no GL (configured with SF_WITH_GL=OFF)"};
  return Opened{frame::makeCpuBackend(), "the CPU (a build without GL)"};
}

}  // namespace sf::backends
