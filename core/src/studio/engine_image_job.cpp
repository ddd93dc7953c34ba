// Image mode's composition as `stylefocus compose` states it (issue 14; the strokes are Chen et
// al.'s eq. 7 sources, §IV.B). Beyond the paper: the translation of the studio's document into
// the command line's job text.
#include "sf/studio/image_job.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sf/base/atomic_file.h"

namespace sf::studio {

namespace {

// A float as text that reads back as the same float.
std::string floatText(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
  return buf;
}

// A settings value as `--set key=value` takes it.
std::string valueText(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

}  // namespace

nlohmann::json strokesJson(const std::vector<PaintStroke>& strokes) {
  nlohmann::json arr = nlohmann::json::array();
  for (const auto& s : strokes) {
    if (s.points.empty()) continue;
    const float r = std::max(s.radiusPx, 0.f);
    const float step = std::max(r * 0.5f, 0.5f);
    nlohmann::json circles = nlohmann::json::array();
    auto add = [&](glm::vec2 p) { circles.push_back({p.x, p.y, r}); };
    add(s.points[0]);
    for (std::size_t i = 1; i < s.points.size(); ++i) {
      const glm::vec2 a = s.points[i - 1], b = s.points[i];
      const float len = glm::length(b - a);
      const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
      for (int k = 1; k <= n; ++k) add(a + (b - a) * (static_cast<float>(k) / static_cast<float>(n)));
    }
    arr.push_back({{"style", s.style}, {"circles", std::move(circles)}});
  }
  return {{"strokes", std::move(arr)}};
}

Result<compose::ComposeJobText> jobTextFor(const ImageDoc& d, const std::filesystem::path& strokesFile) {
  compose::ComposeJobText t;
  t.styles.clear();
  for (std::size_t i = 0; i < d.styles.size(); ++i) t.styles += (i ? "," : "") + d.styles[i];
  for (std::size_t i = 0; i < d.levels.size(); ++i) t.levels += (i ? "," : "") + floatText(d.levels[i]);
  // No source named: the command line's default (saliency), as `compose` without --importance.
  if (!d.importance.empty()) t.importance = d.importance;
  const bool painted = std::any_of(d.strokes.begin(), d.strokes.end(), [](const PaintStroke& s) { return !s.points.empty(); });
  if (painted) {
    if (strokesFile.empty()) return Error{"painted strokes need a strokes file to be written"};
    SF_TRY(writeFileAtomic(strokesFile, strokesJson(d.strokes).dump(1) + "\n"));
    if (d.importance.empty()) t.importance.clear();  // the strokes alone
    t.importance.push_back("strokes:" + strokesFile.string());
  }
  t.combine = d.combine;
  t.refine = d.refine;
  if (!d.set.is_null() && !d.set.is_object()) return Error{"image settings: expected an object of key -> value"};
  if (d.set.is_object())
    for (auto it = d.set.begin(); it != d.set.end(); ++it) t.sets.push_back(it.key() + "=" + valueText(it.value()));
  t.centrePrior = d.centrePrior;
  return t;
}

std::vector<std::string> composeArgsFor(const compose::ComposeJobText& job, const std::string& input,
                                        const std::string& output) {
  std::vector<std::string> a{"compose", input, "-o", output, "--styles", job.styles};
  if (!job.levels.empty()) a.insert(a.end(), {"--levels", job.levels});
  for (const auto& s : job.importance) a.insert(a.end(), {"--importance", s});
  a.insert(a.end(), {"--combine", job.combine, "--refine", job.refine});
  for (const auto& s : job.sets) a.insert(a.end(), {"--set", s});
  a.insert(a.end(), {"--centre-prior", floatText(job.centrePrior)});
  return a;
}

}  // namespace sf::studio
