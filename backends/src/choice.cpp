#include "sf/backends/open_backend.h"

namespace sf::backends {

Result<Choice> parseChoice(std::string_view text) {
  if (text == "auto") return Choice::Auto;
  if (text == "cpu") return Choice::Cpu;
  if (text == "gl") return Choice::Gl;
  return Error{"backend \"" + std::string(text) + "\": expected auto, cpu or gl"};
}

}  // namespace sf::backends
