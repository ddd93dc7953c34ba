// The CPU twin of GL's mipmapped sRGB texture look-up (core/colour/texture_pyramid.h).
#include <cmath>

#include <gtest/gtest.h>

#include "sf/base/srgb.h"
#include "sf/colour/texture_pyramid.h"

using namespace sf;

namespace {
scene::Texture texture(int w, int h, auto&& colourAt) {
  scene::Texture t;
  t.width = w;
  t.height = h;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const glm::ivec3 c = colourAt(x, y);
      t.rgba.insert(t.rgba.end(), {static_cast<std::uint8_t>(c.r), static_cast<std::uint8_t>(c.g), static_cast<std::uint8_t>(c.b), 255});
    }
  return t;
}
}  // namespace

TEST(TexturePyramid, SrgbConversionRoundTrips) {
  for (int v = 0; v < 256; ++v) EXPECT_EQ(sf::linearToSrgb(sf::srgbToLinear(static_cast<std::uint8_t>(v))), v);
  EXPECT_NEAR(sf::srgbToLinear(128), 0.2158f, 1e-4f);  // sRGB mid-grey is ~22 % linear
}

TEST(TexturePyramid, LevelsHalveDownToOneTexelAndKeepAConstantColour) {
  colour::TexturePyramid p(texture(20, 12, [](int, int) { return glm::ivec3(200, 90, 30); }));
  EXPECT_EQ(p.levelCount(), 5);  // 20x12, 10x6, 5x3, 2x1, 1x1
  for (float lod : {0.f, 0.5f, 1.7f, 3.f, 9.f}) {
    const glm::vec3 c = p.sample({0.37f, 0.61f}, lod);
    EXPECT_NEAR(c.r, sf::srgbToLinear(200), 2e-3f) << "lod " << lod;
    EXPECT_NEAR(c.b, sf::srgbToLinear(30), 2e-3f);
  }
}

TEST(TexturePyramid, FiltersInLinearLightAndWrapsAround) {
  // Black and white columns: level 1 averages them in linear light (0.5, not sRGB 0.5 = 0.21).
  colour::TexturePyramid p(texture(8, 8, [](int x, int) { return x % 2 ? glm::ivec3(255) : glm::ivec3(0); }));
  EXPECT_NEAR(p.sample({0.3f, 0.3f}, 1.f).g, 0.5f, 0.01f);
  // At level 0, a texel centre returns that texel, and uv + 1 the same (GL_REPEAT).
  const glm::vec3 a = p.sample({1.5f / 8.f, 0.5f / 8.f}, 0.f), b = p.sample({1.f + 1.5f / 8.f, -1.f + 0.5f / 8.f}, 0.f);
  EXPECT_NEAR(a.r, 1.f, 1e-5f);
  EXPECT_NEAR(b.r, 1.f, 1e-5f);
  // Halfway between two levels: the mean of both.
  const float l0 = p.sample({0.3f, 0.3f}, 0.f).r, l1 = p.sample({0.3f, 0.3f}, 1.f).r;
  EXPECT_NEAR(p.sample({0.3f, 0.3f}, 0.5f).r, 0.5f * (l0 + l1), 1e-5f);
}
