// Issue 11, item 6: each built-in style is recognisably itself and shows its emphasis. On the
// default scene (the embedded FZK-Haus) with a 2D focus on the model's left, every pair of
// built-in styles differs by at least 8 levels (mean absolute difference over pixels and
// channels), and every style but `uniform` (the paper's control condition) shows the focus: the
// focus third of the model over its far third in saturation, contrast or line ink is >= 1.3.
#include <cstdio>
#include <map>

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "sf/frame/frame_setup.h"
#include "sf/frame/renderer.h"
#include "sf/io/scene_file.h"
#include "sf/scene/load_model.h"

namespace sf::frame {
namespace {

struct Rendered {
  cv::Mat image, coverage, lines;  // BGR; the model's coverage; line ink
};

// Ratios of the focus third of the model's extent to its far third.
struct Emphasis {
  double saturation = 0, contrast = 0, ink = 0;
  double strongest() const { return std::max({saturation, contrast, ink}); }
};

Emphasis emphasisOf(const Rendered& r, const cv::Rect& box) {
  const int w3 = box.width / 3;
  const cv::Rect focusR(box.x, box.y, w3, box.height), farR(box.br().x - w3, box.y, w3, box.height);
  cv::Mat lab;
  cv::Mat f;
  r.image.convertTo(f, CV_32F, 1 / 255.0);
  cv::cvtColor(f, lab, cv::COLOR_BGR2Lab);
  auto stats = [&](const cv::Rect& rr, double& chroma, double& lStd, double& ink) {
    const cv::Mat mask = r.coverage(rr) > 0.5f;
    std::vector<cv::Mat> ch;
    cv::split(lab(rr), ch);
    cv::Mat c;
    cv::magnitude(ch[1], ch[2], c);
    chroma = cv::mean(c, mask)[0];
    cv::Scalar m, s;
    cv::meanStdDev(ch[0], m, s, mask);
    lStd = s[0];
    ink = cv::sum(r.lines(rr))[0] / 255.0 / rr.area();
  };
  double c0, s0, i0, c1, s1, i1;
  stats(focusR, c0, s0, i0);
  stats(farR, c1, s1, i1);
  auto ratio = [](double a, double b) { return b > 1e-9 ? a / b : (a > 1e-9 ? 1e9 : 1.0); };
  return {ratio(c0, c1), ratio(s0, s1), ratio(i0, i1)};
}

TEST(BuiltinStyles, EachLooksLikeItselfAndShowsItsFocus) {
  auto sceneFile = io::sceneOrModel("");
  ASSERT_TRUE(sceneFile.ok()) << sceneFile.error().message;
  scene::LoadOptions lo;
  lo.upAxis = sceneFile->up;
  lo.useCache = false;
  auto model = scene::loadModel(sceneFile->modelPath(), lo);
  ASSERT_TRUE(model.ok()) << model.error().message;
  Renderer r(makeCpuBackend());
  r.setScene(*model, {sceneFile->colourRules, {}});
  Overrides o;
  o.width = 640;
  o.height = 360;
  auto base = resolveSetup(*sceneFile, *model, o);
  ASSERT_TRUE(base.ok()) << base.error().message;
  // The model's extent on screen, then a 2D focus in the middle of its left sixth.
  cv::Rect box;
  {
    FrameSpec spec = frameSpecFor(*base);
    spec.lines = false;
    spec.readEmphasis = true;
    auto f = r.render(spec);
    ASSERT_TRUE(f.ok()) << f.error().message;
    box = cv::boundingRect(f->coverage > 0.5f);
  }
  focus::Focus fo;
  fo.model = focus::FocusModel::Point2D;
  fo.point2d = {(box.x + box.width / 6.f) / 640.f, (box.y + 0.5f * box.height) / 360.f};
  o.focus = fo;
  std::map<std::string, Rendered> out;
  for (const std::string& name : style::builtinStyleNames()) {
    o.style = name;
    auto setup = resolveSetup(*sceneFile, *model, o);
    ASSERT_TRUE(setup.ok()) << setup.error().message;
    FrameSpec spec = frameSpecFor(*setup);
    spec.readEmphasis = true;
    spec.style.lineHysteresis = false;
    auto f = r.render(spec);
    ASSERT_TRUE(f.ok()) << f.error().message;
    out[name] = {f->image, f->coverage, f->lines.coverage};
    const Emphasis e = emphasisOf(out[name], box);
    std::printf("%-11s focus/far: saturation %.2f, contrast %.2f, line ink %.2f\n", name.c_str(), e.saturation,
                e.contrast, e.ink);
    if (name != "uniform") {
      EXPECT_GE(e.strongest(), 1.3) << name << " must show its emphasis";
    }
  }
  for (auto a = out.begin(); a != out.end(); ++a)
    for (auto b = std::next(a); b != out.end(); ++b) {
      cv::Mat d;
      cv::absdiff(a->second.image, b->second.image, d);
      const cv::Scalar m = cv::mean(d);
      const double mad = (m[0] + m[1] + m[2]) / 3.0;
      std::printf("%-11s vs %-11s: %.1f levels\n", a->first.c_str(), b->first.c_str(), mad);
      EXPECT_GE(mad, 8.0) << a->first << " and " << b->first << " look alike";
    }
}

}  // namespace
}  // namespace sf::frame
