// The stimuli of a study rendered (Cole et al. 2006, §4.1).
#include "sf/eval/study_render.h"

#include <algorithm>

namespace sf::eval {

Result<StudyImages> renderStudy(frame::Renderer& renderer, const StudyManifest& plan,
                                std::span<const frame::RenderSetup> setups, const StudyRenderOptions& options) {
  if (setups.size() != plan.focalPoints.size() || setups.empty())
    return Error{"renderStudy: one setup per focal point is needed"};
  const int total = static_cast<int>(plan.stimuli.size() + setups.size());
  int done = 0;
  auto tick = [&] {
    ++done;
    if (options.progress) options.progress(done, total);
  };
  auto specFor = [&](const frame::RenderSetup& s, const style::Style& st) {
    frame::FrameSpec spec = frame::frameSpecFor(s);
    spec.style = st;
    spec.msaa = options.msaa;
    spec.lines = options.lines && st.linesEnabled;
    return spec;
  };
  StudyImages out;
  for (const auto& s : setups) {
    frame::FrameSpec spec = specFor(s, s.style);
    spec.lines = false;  // E(p) alone
    spec.readEmphasis = true;
    SF_ASSIGN(auto f, renderer.render(spec));
    out.emphasis.push_back(f.emphasis.clone());
    tick();
  }
  for (const auto& stim : plan.stimuli) {
    SF_ASSIGN(const StimulusType type, stimulusType(stim.type));
    std::size_t fp = 0;
    if (!isControl(type)) {
      auto it = std::find_if(plan.focalPoints.begin(), plan.focalPoints.end(),
                             [&](const FocalPoint& f) { return f.name == stim.focalPoint; });
      if (it == plan.focalPoints.end()) return Error{stim.file + ": no focal point \"" + stim.focalPoint + "\""};
      fp = static_cast<std::size_t>(it - plan.focalPoints.begin());
    }
    const frame::RenderSetup& s = setups[fp];
    SF_ASSIGN(auto f, renderer.render(specFor(s, stimulusStyle(s.style, type, plan.uniformLevel))));
    out.stimuli.push_back(f.image.clone());
    tick();
  }
  return out;
}

}  // namespace sf::eval
