// How much memory a frame will take, estimated before it is started, so that an absurd --size
// stops with a message instead of exhausting the machine (the check: sf::checkMemoryEstimate).
// The coefficients are measured peak resident sizes (docs/performance.md, "Memory"), rounded up.
#pragma once

#include <cstddef>
#include <cstdint>

namespace sf::frame {

// A Cole frame of width x height with `msaa` samples over a mesh of `triangles`, with or without
// the line passes.
std::uint64_t estimateFrameBytes(int width, int height, int msaa, std::size_t triangles, bool lines);

// A Chen composition of one width x height image with `styles` styles.
std::uint64_t estimateComposeBytes(int width, int height, int styles);

}  // namespace sf::frame
