// The focus pull as a timeline (issue 13; the focus pull is Cole et al. 2006 §3.1 and Fig. 3,
// the animation beyond the paper): a scene file's keyframes (sf/io/scene_keyframes.h) evaluated
// at a frame. Each track — focus, each style parameter, the camera — is interpolated between its
// own two keys around the time, with the earlier key's easing:
//   focus: the point (3d, plane) or image point (2d) linearly; between two segmentation keys each
//     component's emphasis linearly (a cross-fade, focus::crossFadeFocusValues: the setup's
//     `focus` is the earlier key's, its `focusFrame` holds the values in between); a change of
//     model switches at the later key;
//   style parameters: through the table's typed interpolation (sf::interpolateParam: numbers
//     linearly and clamped to range, ints rounded, bools, strings and enums step at the later key);
//   camera: an orbit about the target — the target linearly, the eye's distance geometrically and
//     its azimuth (the shorter way round) and elevation about the up axis linearly, the field of
//     view linearly — so that the view never flips (the elevation is kept within ±89°).
// A frame's setup is a function of its number alone: the setup at its time (setupAtTime), which
// the studio also evaluates between frames, so that scrubbing is smooth.
#pragma once

#include <string>
#include <vector>

#include "sf/base/result.h"
#include "sf/frame/frame_setup.h"
#include "sf/io/scene_keyframes.h"
#include "sf/scene/scene.h"

namespace sf::anim {

// t in [0, 1] eased: linear; smooth = smoothstep 3t² − 2t³; ease-in t²; ease-out 1 − (1 − t)².
float ease(io::Easing e, float t);

// The orbit between two cameras about their (interpolated) target, with a stable up (a's).
scene::Camera orbitBetween(const scene::Camera& a, const scene::Camera& b, float t);

class Timeline {
 public:
  // `base` is the still the scene file resolves to (frame_setup.h); the keys change it per frame.
  // `s` must outlive the timeline.
  Timeline(io::Animation anim, frame::RenderSetup base, const scene::Scene& s);

  int frameCount() const { return frames_; }
  double fps() const { return anim_.fps; }
  // The time of a frame: the first at 0, the last at the last key's time.
  double timeOf(int frame) const;
  // setupAtTime(timeOf(frame)), its errors naming the frame.
  Result<frame::RenderSetup> setupAt(int frame) const;
  // The setup at any time in seconds (before the first key: the first keys' values; after the
  // last: the last's). Fails for a time that is not a finite number.
  Result<frame::RenderSetup> setupAtTime(double seconds) const;
  const io::Animation& animation() const { return anim_; }

 private:
  // The setup at time t; `where` begins its errors ("frame 12", "at 0.5 s").
  Result<frame::RenderSetup> evaluate(double t, const std::string& where) const;

  io::Animation anim_;
  frame::RenderSetup base_;
  const scene::Scene* scene_;
  int frames_ = 1;
};

// The quick form of a pull (`stylefocus pull MODEL --from F --to F`): two keys, smooth easing,
// over `seconds` at `fps`.
io::Animation quickPull(const focus::Focus& from, const focus::Focus& to, double seconds, double fps);

// The pull a model gets when nothing says where to pull (`stylefocus pull MODEL`): a 3D focus
// through the middle of its bounds along its wider horizontal axis (X or Z of the Y-up scene),
// from a tenth of the way across to nine tenths.
struct FocusPair {
  focus::Focus from, to;
};
FocusPair acrossModel(const scene::Scene& s);

}  // namespace sf::anim
