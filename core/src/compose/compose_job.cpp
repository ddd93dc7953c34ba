// One composition as its user states it (Chen et al., §III–V), parsed once and run on an image:
// the job `stylefocus compose` and stylefocus-studio's image mode share (issue 14). Beyond the
// paper: the checks and their texts are the command line's.
#include "sf/compose/compose_job.h"

#include <cmath>

namespace sf::compose {

Result<ComposeJob> parseComposeJob(const ComposeJobText& text) {
  if (!std::isfinite(text.centrePrior) || text.centrePrior < 0.f || text.centrePrior > 1.f)
    return Error{"--centre-prior " + std::to_string(text.centrePrior) + ": must lie in [0, 1]"};
  ComposeJob job;
  SF_ASSIGN(job.options.styles, parseStyleList(text.styles));
  if (!text.levels.empty()) {
    SF_ASSIGN(job.options.levels, parseLevels(text.levels, job.options.styles.size()));
  }
  for (const auto& s : text.sets)
    if (Status st = setStyleParam(job.options.settings, s); !st.ok())
      return Error{"--set " + s + ": " + st.error().message};
  importance::ImportanceContext& ic = job.context;
  ic.styleNames = styleNames(job.options.styles);
  ic.levels = levelsOf(job.options);
  ic.centrePrior = text.centrePrior;
  auto op = importance::parseCombineOp(text.combine);
  if (!op) return Error::at("--combine", op.error().message);
  ic.combine = *op;
  auto refine = importance::parseRefine(text.refine);
  if (!refine) return Error::at("--refine", refine.error().message);
  ic.refine = *refine;
  SF_ASSIGN(job.importance, importance::parseImportanceSpecs(text.importance));
  return job;
}

Result<ComposeOutput> runComposeJob(const ComposeJob& job, const StyleInput& input) {
  ComposeOptions options = job.options;
  preferGeometryLines(options.settings, input);
  ComposeOutput out;
  SF_ASSIGN(out.importance, importance::frameImportance(job.importance, input.image, job.context));
  SF_ASSIGN(out.image, compose(input, out.importance, options, &out.report));
  return out;
}

}  // namespace sf::compose
