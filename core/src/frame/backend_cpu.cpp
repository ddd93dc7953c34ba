// The CPU backend (Cole et al. 2006, §3.2–3.3): the frame's raster passes drawn by core's own
// rasterisers — no GL, no EGL. Stage 1 is colour::TriangleRasteriser's visibility buffer (one per
// sample position at GL's standard positions), stage 2 colour::SceneShading (averaged over the
// samples as GL's resolve averages), stage 3 colour::ColourComposite; the line passes are
// lines::drawCapsules and drawStrokes (the line samples are tested against depth() in core). Each is the twin of a GL pass and
// is held to it by tests (tests/gl).
#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

#include "sf/colour/colour_composite.h"
#include "sf/colour/shade_layers.h"
#include "sf/colour/triangle_raster.h"
#include "sf/frame/backend.h"
#include "sf/style/line_textures.h"

namespace sf::frame {

namespace {

constexpr int kTextureLength = 256, kTextureAcross = 32;

// The standard 2x and 4x sample positions (GL's, y up: (0.75, 0.75) (0.25, 0.25), and (0.375,
// 0.125) (0.875, 0.375) (0.125, 0.625) (0.625, 0.875)), here within the pixel from its top-left,
// y down. One sample: none (the pixel centre, no resolve).
const std::vector<glm::vec2>& samplePattern(int samples) {
  static const std::vector<glm::vec2> none, two{{0.75f, 0.25f}, {0.25f, 0.75f}},
      four{{0.375f, 0.875f}, {0.875f, 0.625f}, {0.125f, 0.375f}, {0.625f, 0.125f}};
  return samples <= 1 ? none : samples == 2 ? two : four;
}

// The projection shifted so that sample o (from the pixel's top-left) lands on the pixel centre:
// the image moves by (0.5 - o) px, right in x, down in y (NDC y runs up).
glm::mat4 shiftedTo(const glm::vec2& o, int W, int H, const glm::mat4& viewProj) {
  glm::mat4 shift(1.f);
  shift[3][0] = 2.f * (0.5f - o.x) / static_cast<float>(W);
  shift[3][1] = -2.f * (0.5f - o.y) / static_cast<float>(H);
  return shift * viewProj;
}

class CpuBackend final : public Backend {
 public:
  const char* name() const override { return "cpu"; }
  std::string description() const override { return "CPU (core rasterisers, oneTBB)"; }

  void setScene(std::shared_ptr<const scene::Scene> s) override {
    scene_ = std::move(s);
    shading_ = std::make_unique<colour::SceneShading>(*scene_);
    haveVisibility_ = false;
    centreLayers_.points.release();  // points of the old scene's triangles
    for (auto& l : sampleLayers_) l.points.release();
  }

  int samplesFor(int msaa) const override { return msaa <= 1 ? 1 : msaa == 2 ? 2 : 4; }

  Status drawVisibility(const View& v) override {
    if (!scene_) return Error{"render: no scene"};
    view_ = v;
    const glm::mat4 vp = v.viewProjection();
    rasteriser_.draw(scene_->mesh, vp, v.width, v.height, centre_);
    ++counts_.visibilityPasses;
    const auto& pattern = samplePattern(v.samples);
    sampleVis_.resize(pattern.size());
    sampleLayers_.resize(pattern.size());
    for (std::size_t k = 0; k < pattern.size(); ++k) {
      rasteriser_.draw(scene_->mesh, shiftedTo(pattern[k], v.width, v.height, vp), v.width, v.height, sampleVis_[k]);
      ++counts_.visibilityPasses;
    }
    haveVisibility_ = true;
    return okStatus();
  }

  Status shade(const ShadeInputs& in, ShadeParts parts) override {
    if (!haveVisibility_) return Error{"render: shading before the visibility pass"};
    colour::ShadeSpec ss{view_.camera, *in.focus, *in.style,
                         std::vector<glm::vec3>(in.componentColours.begin(), in.componentColours.end()), false};
    const bool colourToo = parts & kShadeColour, emphasisToo = parts & kShadeEmphasis;
    const colour::ShadeParts what = colourToo && emphasisToo ? colour::ShadeParts::All
                                    : colourToo              ? colour::ShadeParts::Colour
                                                             : colour::ShadeParts::Emphasis;
    if (colourToo) ++counts_.colourShades;
    if (emphasisToo) ++counts_.emphasisShades;
    const auto& pattern = samplePattern(view_.samples);
    const int W = view_.width, H = view_.height;
    // Focus-only frames keep each pixel's point for the next ones, up to a budget.
    ss.keepPoints = static_cast<double>(sizeof(glm::vec3)) * W * H * static_cast<double>(std::max<std::size_t>(pattern.size(), 1)) <=
                    colour::kKeptPointsBytes;
    if (pattern.empty()) {
      shading_->shade(*scene_, centre_, ss, centreLayers_, what);
      sharp_ = centreLayers_.sharp;
      emphasis_ = centreLayers_.emphasisTimesCoverage;
      return okStatus();
    }
    // One pass per sample position (the view rays through it), the premultiplied layers averaged:
    // what GL's multisample resolve does, shaded per sample. Only the parts asked for. The sums
    // and the average are kept buffers, written in parallel (the first sample's pass writes them):
    // fresh ones cost a serial clear and page faults per frame, at 4 samples a fifth of a pull's.
    if (colourToo) sumColour_.create(H, W, CV_32SC4);
    if (emphasisToo) sumE_.create(H, W, CV_32FC2);
    for (std::size_t k = 0; k < pattern.size(); ++k) {
      ss.samplePosition = pattern[k];
      shading_->shade(*scene_, sampleVis_[k], ss, sampleLayers_[k], what);
      const colour::ShadedLayers& L = sampleLayers_[k];
      const bool first = k == 0;
      tbb::parallel_for(0, H, [&](int y) {
        const cv::Vec4b* c = L.sharp.ptr<cv::Vec4b>(y);
        if (colourToo) {
          cv::Vec4i* sc = sumColour_.ptr<cv::Vec4i>(y);
          for (int x = 0; x < W; ++x) {
            const cv::Vec4i v(c[x][0], c[x][1], c[x][2], c[x][3]);
            sc[x] = first ? v : sc[x] + v;
          }
        }
        if (emphasisToo) {
          const float* e = L.emphasisTimesCoverage.ptr<float>(y);
          cv::Vec2f* se = sumE_.ptr<cv::Vec2f>(y);
          for (int x = 0; x < W; ++x) {
            const cv::Vec2f v(e[x], c[x][3] ? 1.f : 0.f);
            se[x] = first ? cv::Vec2f(0.f, 0.f) + v : se[x] + v;  // 0 + v, as from a cleared sum
          }
        }
      });
    }
    const int n = static_cast<int>(pattern.size());
    const float inv = static_cast<float>(1.0 / n);  // 1/2 or 1/4: exact
    if (emphasisToo) {
      meanE_.create(H, W, CV_32FC2);
      tbb::parallel_for(0, H, [&](int y) {
        const float* se = sumE_.ptr<float>(y);
        float* d = meanE_.ptr<float>(y);
        for (int x = 0; x < 2 * W; ++x) d[x] = se[x] * inv;
      });
      emphasis_ = meanE_;
    }
    if (colourToo) {
      sharp_.create(H, W, CV_8UC4);
      tbb::parallel_for(0, H, [&](int y) {
        const cv::Vec4i* sc = sumColour_.ptr<cv::Vec4i>(y);
        cv::Vec4b* d = sharp_.ptr<cv::Vec4b>(y);
        for (int x = 0; x < W; ++x)
          for (int c = 0; c < 4; ++c) d[x][c] = static_cast<uchar>((sc[x][c] + n / 2) / n);
      });
    }
    return okStatus();
  }

  Status composite(const style::Style& st, bool fxaa, bool colourUnchanged, cv::Mat& bgr) override {
    if (sharp_.empty()) return Error{"render: composite before shading"};
    colour::CompositeOptions co;
    co.fxaa = fxaa && view_.samples <= 1;
    co.sameColour = colourUnchanged;  // the pyramid's colour levels are kept
    composite_.run(sharp_, emphasis_, st, co, bgr);
    if (!composite_.timings().colourLevelsKept) ++counts_.colourLevelBuilds;
    ++counts_.composites;
    return okStatus();
  }

  SharpLayers readSharpLayers() override {
    SharpLayers out;
    out.colour = sharp_.clone();
    if (emphasis_.channels() == 2) {
      out.emphasis = emphasis_.clone();
    } else {  // one sample: coverage from alpha
      cv::Mat cov;
      cv::extractChannel(sharp_, cov, 3);
      cov.convertTo(cov, CV_32F, 1.0 / 255.0);
      cv::merge(std::vector<cv::Mat>{emphasis_, cov}, out.emphasis);
    }
    return out;
  }

  cv::Mat depth() override {
    // The centre pass's depth, used in place (valid until the next visibility pass).
    return cv::Mat(view_.height, view_.width, CV_32F, centre_.depth.data());
  }

  Result<AuxLayers> readAux(const ShadeInputs& in) override {
    if (!haveVisibility_) return Error{"render: no visibility pass to read"};
    colour::ShadeSpec ss{view_.camera, *in.focus, *in.style,
                         std::vector<glm::vec3>(in.componentColours.begin(), in.componentColours.end()), true};
    colour::ShadedLayers aux;
    shading_->shade(*scene_, centre_, ss, aux);
    return AuxLayers{aux.exactEmphasis, aux.positions, aux.ids};
  }

  IdBuffer drawPriorityBuffer(std::span<const lines::IdCapsule> capsules) override {
    IdBuffer out;
    out.ids = cv::Mat::zeros(view_.height, view_.width, CV_32SC1);
    lines::drawCapsules(out.ids, capsules);
    return out;
  }

  cv::Mat drawStrokes(const Strokes& s) override {
    if (textures_.empty())
      for (std::size_t k = 0; k < style::lineTextureNames().size(); ++k)
        textures_.push_back(lines::makeStrokeTexture(
            style::makeLineTexture(static_cast<style::LineTexture>(k), kTextureLength, kTextureAcross)));
    const lines::StrokeLook look{&textures_[static_cast<std::size_t>(s.strongTexture)],
                                 &textures_[static_cast<std::size_t>(s.weakTexture)], s.periodPx};
    cv::Mat coverage = cv::Mat::zeros(view_.height, view_.width, CV_8UC1);
    lines::drawStrokes(coverage, s.points, s.start, look);
    return coverage;
  }

 private:
  std::shared_ptr<const scene::Scene> scene_;
  std::unique_ptr<colour::SceneShading> shading_;
  colour::TriangleRasteriser rasteriser_;
  View view_;
  bool haveVisibility_ = false;
  colour::VisibilityBuffer centre_;                 // the pixel centres' pass: depth, aux, one-sample frames
  std::vector<colour::VisibilityBuffer> sampleVis_;  // one per sample position (samples > 1)
  colour::ShadedLayers centreLayers_;
  std::vector<colour::ShadedLayers> sampleLayers_;
  cv::Mat sharp_, emphasis_;  // stage 2's result: CV_8UC4, and CV_32F (one sample) or CV_32FC2
  cv::Mat sumColour_, sumE_, meanE_;  // the samples' sums and the emphasis's mean (samples > 1)
  colour::ColourComposite composite_;
  std::vector<lines::StrokeTexture> textures_;
};

}  // namespace

std::unique_ptr<Backend> makeCpuBackend() { return std::make_unique<CpuBackend>(); }

}  // namespace sf::frame
