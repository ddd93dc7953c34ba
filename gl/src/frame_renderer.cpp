#include "sf/gl/frame_renderer.h"

#include <chrono>
#include <future>

#include <tbb/parallel_for.h>

namespace sf::gl {

namespace {
cv::Vec3b bgr8(const glm::vec3& c) {
  auto ch = [](float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.f, 1.f) * 255.f)); };
  return {ch(c.b), ch(c.g), ch(c.r)};
}
}  // namespace

cv::Mat compositeLines(const cv::Mat& colour, const cv::Mat& coverage, const glm::vec3& lineColour) {
  CV_Assert(colour.type() == CV_8UC3 && coverage.type() == CV_8UC1 && colour.size() == coverage.size());
  cv::Mat out(colour.size(), CV_8UC3);
  const cv::Vec3b lc = bgr8(lineColour);
  tbb::parallel_for(tbb::blocked_range<int>(0, colour.rows, 16), [&](const auto& r) {
    for (int y = r.begin(); y < r.end(); ++y) {
      const auto* c = colour.ptr<cv::Vec3b>(y);
      const auto* a = coverage.ptr<std::uint8_t>(y);
      auto* o = out.ptr<cv::Vec3b>(y);
      for (int x = 0; x < colour.cols; ++x) {
        const int ai = a[x];
        if (ai == 0) {
          o[x] = c[x];
          continue;
        }
        for (int k = 0; k < 3; ++k)
          o[x][k] = static_cast<std::uint8_t>((c[x][k] * (255 - ai) + lc[k] * ai + 127) / 255);
      }
    }
  });
  return out;
}

cv::Mat linesLayerRgba(const cv::Mat& coverage, const glm::vec3& lineColour) {
  CV_Assert(coverage.type() == CV_8UC1);
  const cv::Vec3b lc = bgr8(lineColour);
  cv::Mat out(coverage.size(), CV_8UC4, cv::Scalar(0, 0, 0, 0));
  for (int y = 0; y < coverage.rows; ++y) {
    const auto* a = coverage.ptr<std::uint8_t>(y);
    auto* o = out.ptr<cv::Vec4b>(y);
    for (int x = 0; x < coverage.cols; ++x)
      if (a[x]) o[x] = {lc[0], lc[1], lc[2], a[x]};
  }
  return out;
}

FrameRenderer::~FrameRenderer() = default;

Result<std::unique_ptr<FrameRenderer>> FrameRenderer::create() {
  std::unique_ptr<FrameRenderer> r(new FrameRenderer());
  SF_ASSIGN(r->colour_, ColourRenderer::create());
  SF_ASSIGN(r->lines_, LineRenderer::create());
  return r;
}

void FrameRenderer::setScene(const scene::Scene& s, float creaseAngleDeg, const std::filesystem::path& cacheDir) {
  colour_->setScene(s);
  lines_->setScene(s, creaseAngleDeg, cacheDir);
}

Result<Frame> FrameRenderer::render(const FrameSpec& spec) {
  auto t0 = std::chrono::steady_clock::now();
  Frame f;
  ColourFrameSpec cs;
  cs.camera = spec.camera;
  cs.focus = spec.focus;
  cs.style = spec.style;
  cs.componentColours = spec.componentColours;
  cs.width = spec.width;
  cs.height = spec.height;
  cs.msaa = spec.msaa;
  cs.fxaa = spec.fxaa;
  cs.readEmphasis = spec.readEmphasis;
  cs.raster = spec.colourRaster;
  f.drewLines = spec.lines && spec.style.linesEnabled;
  LineFrameSpec ls;
  ls.camera = spec.camera;
  ls.focus = spec.focus;
  ls.style = spec.style;
  ls.width = spec.width;
  ls.height = spec.height;
  ls.temporal = spec.temporal;
  ls.idRaster = spec.idRaster;
  ls.wantStrokes = spec.wantStrokes;
  // The lines' CPU sampling runs on another thread while this one issues the colour pass and
  // waits for its read-back: on a GPU, or wherever the rasteriser leaves a core idle, it is free.
  const bool overlap = f.drewLines && spec.overlapLineSampling;
  std::future<LineSamples> samples;
  if (overlap) samples = std::async(std::launch::async, [&] { return lines_->sample(ls); });
  auto colour = colour_->render(cs);
  // The colour pass's own time; the lines' time below starts where it ended, so waiting for the
  // overlapped sampling counts to the lines.
  auto t1 = std::chrono::steady_clock::now();
  LineSamples taken = overlap ? samples.get() : LineSamples{};
  if (!colour.ok()) return colour.error();
  f.colour = std::move(*colour);
  f.colourMs = std::chrono::duration<double, std::milli>(t1 - t0).count();
  if (f.drewLines) {
    // Reuse the colour pass's depth: its framebuffer, or its CPU visibility buffer.
    ls.sceneDepthFramebuffer = colour_->sceneDepthFramebuffer();
    if (const colour::VisibilityBuffer* vis = colour_->cpuVisibility()) ls.sceneDepth = vis->depth.data();
    if (!overlap) taken = lines_->sample(ls);
    SF_ASSIGN(f.lines, lines_->render(ls, std::move(taken)));
  } else {
    f.lines.coverage = cv::Mat(spec.height, spec.width, CV_8UC1, cv::Scalar(0));
  }
  auto t2 = std::chrono::steady_clock::now();
  f.linesMs = std::chrono::duration<double, std::milli>(t2 - t1).count();
  f.image = f.drewLines ? compositeLines(f.colour.image, f.lines.coverage, spec.style.lineColour) : f.colour.image.clone();
  if (spec.wantLayers) {
    f.colourOnly = f.colour.image;
    f.linesRgba = linesLayerRgba(f.lines.coverage, spec.style.lineColour);
  }
  auto t3 = std::chrono::steady_clock::now();
  f.compositeMs = std::chrono::duration<double, std::milli>(t3 - t2).count();
  f.milliseconds = std::chrono::duration<double, std::milli>(t3 - t0).count();
  return f;
}

}  // namespace sf::gl
