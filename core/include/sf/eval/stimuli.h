// The eye-tracking study's stimuli (Cole et al. 2006, §4.1): for one scene and a focal point,
// eight kinds of rendering, each a style derived from the artist's. Types 1-3 are the uniform
// controls (one each, whatever the focal point); types 4-8 are emphasised, one per focal point;
// with the paper's two focal points, thirteen versions of a scene.
#pragma once

#include <span>
#include <string>

#include "sf/base/result.h"
#include "sf/style/style.h"

namespace sf::eval {

// What a stimulus does with one channel (colour, or lines).
enum class Treatment {
  Emphasised,  // as the style has it: the transfer functions follow E
  Uniform,     // each transfer function of the channel held at one value, its value at E = level
  Absent,      // none: no lines, or no colour (the fill faded all the way to the paper)
};

struct StimulusType {
  int number;             // 1..8, the paper's numbering
  Treatment colour;
  Treatment lines;
  const char* slug;       // a file-name stem, e.g. "emphasis-colour-uniform-lines"
  const char* paperText;  // the paper's words, e.g. "emphasis in color only, with uniform lines"
};

// The paper's eight types, in its order.
std::span<const StimulusType> stimulusTypes();
// Type 1..8; an error names the valid range.
Result<StimulusType> stimulusType(int number);
// A control: nothing emphasised (types 1-3).
bool isControl(const StimulusType& t);
// The control a test type is compared with (§4.1, "a corresponding unemphasized image"): the
// same channels present, each uniform — 4, 5 and 6 against 1, 7 against 2, 8 against 3.
StimulusType controlFor(const StimulusType& test);

// The style of a stimulus, from the artist's style `s`. A uniform channel holds every transfer
// function of its group in the one parameter table (style::kColourEffects or style::kLineEffects:
// at_lo = at_hi = its value at E = `uniformLevel`); an absent colour holds fade at 1, an absent
// line layer sets lines.enabled false. The focus and everything else are left as they are, so
// E(p) of a stimulus is the emphasised render's E(p): the paper's E_f measures every stimulus of
// a focal point with it.
style::Style stimulusStyle(const style::Style& s, const StimulusType& t, float uniformLevel);

}  // namespace sf::eval
