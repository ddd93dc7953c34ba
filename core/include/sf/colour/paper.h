// Procedural paper textures (no borrowed images): tileable grain made of a few octaves of
// smooth value noise, plus a faint fibre direction for cold-press paper.
#pragma once

#include <opencv2/core.hpp>

#include "sf/style/style.h"

namespace sf::colour {

// A tileable size×size CV_8UC1 image, mean about 0.5 (128); empty for PaperTexture::None.
cv::Mat makePaperTexture(style::PaperTexture kind, int size = 512, unsigned seed = 7);

}  // namespace sf::colour
