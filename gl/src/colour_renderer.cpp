#include "sf/gl/colour_renderer.h"

#include <chrono>
#include <cmath>

#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "sf/gl/framebuffer.h"
#include "sf/gl/gpu_scene.h"
#include "sf/gl/shader.h"
#include "sf/render/lighting.h"
#include "sf/style/paper.h"

namespace sf::gl {

namespace {
constexpr float kReferenceHeight = 720.f;   // pixel-sized parameters are defined at 720 lines
constexpr float kMaxBlurPx = 8.f;           // the radius of the most blurred level
constexpr int kLevels = 3;                  // blurred levels beside the sharp one

// A transfer function as common.glsl's transferFn takes it: (scale, offset, atLo, atHi) with
// outputs multiplied by outScale. lo >= hi is a step at hi (Transfer's rule); the steep ramp
// below hi is 1e-5 wide, far under one 8-bit step of E.
glm::vec4 tf(const Transfer& t, float outScale = 1.f) {
  const float scale = t.hi > t.lo ? 1.f / (t.hi - t.lo) : 1e5f;
  const float offset = t.hi > t.lo ? -t.lo * scale : 1.f - t.hi * scale;
  return {scale, offset, t.atLo * outScale, t.atHi * outScale};
}

cv::Mat readTexture(GLuint fbo, int attachment, int w, int h, GLenum format, GLenum type, int cvType) {
  cv::Mat m(h, w, cvType);
  glNamedFramebufferReadBuffer(fbo, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(attachment));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, format, type, m.data);
  cv::flip(m, m, 0);
  return m;
}
}  // namespace

struct ColourRenderer::Targets {
  int w, h, msaa;
  std::unique_ptr<Framebuffer> geometry;  // MSAA: colour RGBA8, emphasis RG16F
  std::unique_ptr<Framebuffer> resolved;  // 1 sample, same formats
  // Blur levels 1..3, each at 1/factor resolution; down[i] / scratch[i] are the downsampled
  // copy and the separable-pass scratch at factor 2^i (index 0 unused: full res is `sharp`).
  std::unique_ptr<Framebuffer> level[kLevels + 1];
  int factor[kLevels + 1] = {1, 1, 1, 1};
  // Upsample level k with a cubic B-spline (true) or bilinearly. Only the least blurred level
  // needs the B-spline: the others hold no detail at their texel scale, so bilinear kinks vanish.
  int cubic[kLevels + 1] = {0, 0, 0, 0};
  const Framebuffer* levelSource[kLevels + 1] = {};  // what level k reads this frame
  std::unique_ptr<Framebuffer> down[3];
  std::unique_ptr<Framebuffer> scratch[3];
  std::unique_ptr<Framebuffer> output;    // RGBA8 final
  std::unique_ptr<Framebuffer> aux;       // 1 sample: colour, E (RG32F), position, id
};

ColourRenderer::ColourRenderer() = default;

ColourRenderer::~ColourRenderer() {
  for (auto& [k, t] : paper_) glDeleteTextures(1, &t);
  if (colourSsbo_) glDeleteBuffers(1, &colourSsbo_);
  if (focusSsbo_) glDeleteBuffers(1, &focusSsbo_);
  if (emptyVao_) glDeleteVertexArrays(1, &emptyVao_);
}

Result<std::unique_ptr<ColourRenderer>> ColourRenderer::create() {
  std::unique_ptr<ColourRenderer> r(new ColourRenderer());
  SF_ASSIGN(Program d, Program::build("fullscreen.vert", "downsample.frag"));
  SF_ASSIGN(Program b, Program::build("fullscreen.vert", "blur.frag"));
  // The default feature set compiles now, so that a broken shader fails create(), not a frame.
  SF_ASSIGN(const Program* unused, r->sceneProgram("#define SF_VERTEX_COLOUR\n#define SF_VERTEX_LIGHT\n#define SF_FOCUS_MODEL 3\n"));
  (void)unused;
  r->down_ = std::make_unique<Program>(std::move(d));
  r->blur_ = std::make_unique<Program>(std::move(b));
  glCreateBuffers(1, &r->colourSsbo_);
  glCreateBuffers(1, &r->focusSsbo_);
  glCreateVertexArrays(1, &r->emptyVao_);
  r->software_ = currentContextIsSoftware();
  return r;
}

unsigned ColourRenderer::sceneDepthFramebuffer() const {
  return targets_ && targets_->msaa == 1 && !lastCpu_ ? targets_->geometry->id() : 0;
}

void ColourRenderer::setScene(const scene::Scene& s) {
  gpu_ = std::make_unique<GpuScene>(s, /*withFlat=*/true);
  cpuScene_ = std::make_unique<scene::Scene>();
  cpuScene_->mesh = s.mesh;
  cpuScene_->components = s.components;
  cpuScene_->bounds = s.bounds;
  shading_ = std::make_unique<render::SceneShading>(*cpuScene_);
  lastCpu_ = false;
}

bool ColourRenderer::cpuRasterFor(const ColourFrameSpec& spec, int msaa) const {
  if (spec.raster == Raster::Gl || (spec.raster == Raster::Auto && !software_)) return false;
  return msaa == 1 && shading_ && !shading_->textured();
}

Result<const Program*> ColourRenderer::sceneProgram(const std::string& defines) {
  auto it = scenePrograms_.find(defines);
  if (it != scenePrograms_.end()) return it->second.get();
  SF_ASSIGN(Program p, Program::build("scene.vert", "scene_colour.frag", defines));
  auto& slot = scenePrograms_[defines];
  slot = std::make_unique<Program>(std::move(p));
  return slot.get();
}

ColourRenderer::Targets& ColourRenderer::targetsFor(int w, int h, int msaa) {
  if (targets_ && targets_->w == w && targets_->h == h && targets_->msaa == msaa) return *targets_;
  targets_ = std::make_unique<Targets>();
  Targets& t = *targets_;
  t.w = w;
  t.h = h;
  t.msaa = msaa;
  t.geometry = std::make_unique<Framebuffer>(w, h, std::vector<GLenum>{GL_RGBA8, GL_RG16F}, true, msaa);
  t.resolved = msaa > 1 ? std::make_unique<Framebuffer>(w, h, std::vector<GLenum>{GL_RGBA8, GL_RG16F}, false, 1) : nullptr;
  // Each blur level lives at the coarsest resolution (full, 1/2, 1/4) whose upsampling blur
  // (a cubic B-spline: sigma 0.577 texels) stays below the level's sigma: a blurred image holds no
  // detail above its cut-off, and llvmpipe pays per texel. 8-bit storage: the levels are blended
  // and quantised to 8 bits at the end anyway.
  const std::vector<GLenum> fmt{GL_RGBA8, GL_RG8};
  const float scale = static_cast<float>(h) / kReferenceHeight;
  auto sizeAt = [&](int f) { return std::pair<int, int>(std::max(1, (w + f - 1) / f), std::max(1, (h + f - 1) / f)); };
  for (int i = 1; i <= 2; ++i) {
    auto [sw, sh] = sizeAt(1 << i);
    t.down[i] = std::make_unique<Framebuffer>(sw, sh, fmt, false, 1);
    t.scratch[i] = std::make_unique<Framebuffer>(sw, sh, fmt, false, 1);
  }
  t.scratch[0] = std::make_unique<Framebuffer>(w, h, fmt, false, 1);
  for (int k = 1; k <= kLevels; ++k) {
    float sigma = static_cast<float>(k) * kMaxBlurPx / kLevels * scale * 0.5f;
    int f = 4;
    while (f > 1 && 0.577f * static_cast<float>(f) > 0.9f * sigma) f /= 2;
    if (k > 1) f = std::max(f, t.factor[k - 1]);
    t.factor[k] = f;
    t.cubic[k] = f > 1 && k == 1;
    auto [lw, lh] = sizeAt(f);
    t.level[k] = std::make_unique<Framebuffer>(lw, lh, fmt, false, 1);
  }
  t.output = std::make_unique<Framebuffer>(w, h, std::vector<GLenum>{GL_RGBA8}, false, 1);
  return t;
}

Result<const Program*> ColourRenderer::compositeFor(bool fxaa, bool blur, bool paper, const int cubic[4]) {
  std::string defines;
  if (fxaa) defines += "#define SF_FXAA\n";
  if (blur) defines += "#define SF_BLUR\n";
  if (paper) defines += "#define SF_PAPER\n";
  for (int k = 1; k <= 3; ++k)
    if (blur && cubic[k]) defines += "#define SF_CUBIC" + std::to_string(k) + "\n";
  auto it = composites_.find(defines);
  if (it != composites_.end()) return it->second.get();
  SF_ASSIGN(Program p, Program::build("fullscreen.vert", "composite.frag", defines));
  auto& slot = composites_[defines];
  slot = std::make_unique<Program>(std::move(p));
  return slot.get();
}

unsigned ColourRenderer::paperTexture(const std::string& kind) {
  if (auto it = paper_.find(kind); it != paper_.end()) return it->second;
  cv::Mat p = style::makePaperTexture(kind, 512);
  GLuint tex = 0;
  if (!p.empty()) {
    glCreateTextures(GL_TEXTURE_2D, 1, &tex);
    glTextureStorage2D(tex, 1, GL_R8, p.cols, p.rows);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(tex, 0, 0, 0, p.cols, p.rows, GL_RED, GL_UNSIGNED_BYTE, p.data);
    glTextureParameteri(tex, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(tex, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(tex, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(tex, GL_TEXTURE_WRAP_T, GL_REPEAT);
  }
  paper_[kind] = tex;
  return tex;
}

Result<ColourFrame> ColourRenderer::render(const ColourFrameSpec& spec) {
  if (!gpu_) return Error{"render: no scene uploaded"};
  if (spec.width < 1 || spec.height < 1 || spec.width > 16384 || spec.height > 16384)
    return Error{"render: image size " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                 " is outside 1..16384"};
  if (spec.componentColours.size() != gpu_->componentCount())
    return Error{"render: one colour per component is needed"};
  GLint maxSamples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  const int msaa = std::clamp(spec.msaa, 1, static_cast<int>(maxSamples));
  auto t0 = std::chrono::steady_clock::now();
  const int W = spec.width, H = spec.height;
  const style::Style& st = spec.style;
  lastCpu_ = cpuRasterFor(spec, msaa);
  if (lastCpu_)
    return renderOnCpu(spec, spec.camera.projection(static_cast<float>(W) / static_cast<float>(H)) * spec.camera.view(), t0);
  Targets& T = targetsFor(W, H, msaa);

  // --- per-frame uniforms and buffers ---
  std::vector<glm::vec4> cols(spec.componentColours.size() + 1);
  for (std::size_t i = 0; i < spec.componentColours.size(); ++i) cols[i] = glm::vec4(spec.componentColours[i], 1.f);
  glNamedBufferData(colourSsbo_, static_cast<GLsizeiptr>(cols.size() * sizeof(glm::vec4)), cols.data(), GL_DYNAMIC_DRAW);
  std::vector<float> foc = spec.focus.componentFocus;
  foc.resize(std::max<std::size_t>(foc.size(), gpu_->componentCount()) + 1, 0.f);
  glNamedBufferData(focusSsbo_, static_cast<GLsizeiptr>(foc.size() * sizeof(float)), foc.data(), GL_DYNAMIC_DRAW);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, colourSsbo_);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, focusSsbo_);

  const scene::Camera& cam = spec.camera;
  const glm::mat4 vp = cam.projection(static_cast<float>(W) / static_cast<float>(H)) * cam.view();
  const render::Lighting lighting = render::lightingFor(st, cam);
  // Scene programs for this frame: flat faces lit per vertex (unindexed triangles) or smooth,
  // the focus model compiled in, with and without a texture; the auxiliary pass evaluates
  // everything per fragment.
  const bool flat = st.flatShading && gpu_->hasFlat();
  const std::string common = std::string("#define SF_VERTEX_COLOUR\n") + (flat ? "#define SF_VERTEX_LIGHT\n" : "#define SF_SMOOTH\n") +
                             "#define SF_FOCUS_MODEL " + std::to_string(static_cast<int>(spec.focus.model)) + "\n";
  SF_ASSIGN(const Program* plainProgram, sceneProgram(common));
  SF_ASSIGN(const Program* texturedProgram, sceneProgram(common + "#define SF_TEXTURE\n"));
  const Program* auxProgram = nullptr;
  if (spec.readAux) {
    SF_ASSIGN(auxProgram, sceneProgram("#define SF_VERTEX_COLOUR\n#define SF_AUX\n"));
  }
  for (const Program* sp : {plainProgram, texturedProgram, auxProgram}) {
    if (!sp) continue;
    sp->set("uViewProj", vp);
    sp->set("uEye", lighting.eye);
    sp->set("uLightDir", lighting.towardsLight);
    sp->set("uAmbient", lighting.ambient);
    sp->set("uKey", lighting.key);
    sp->set("uFlat", st.flatShading ? 1 : 0);
    sp->set("uQuantize", lighting.quantize);
    sp->set("uFocusModel", static_cast<int>(spec.focus.model));
    sp->set("uFocusPoint", spec.focus.point);
    sp->set("uFocusPointPx", spec.focus.pointPx);
    sp->set("uViewDir", spec.focus.viewDir);
    sp->set("uModelDiameter", spec.focus.modelDiameter);
    sp->set("uImageDiameterPx", spec.focus.imageDiameterPx);
    sp->set("uImageHeightPx", static_cast<float>(H));
    sp->set("uEmphasis", glm::vec4(st.d0, st.d1, st.e0, st.e1));
  }

  auto drawScene = [&](bool aux) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    // The same offset as the item buffer's polygons, so that depth can be shared with it.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.f, 1.f);
    auto perRange = [&](int tex) {
      if (aux) {
        auxProgram->use();
        return;
      }
      (tex >= 0 ? texturedProgram : plainProgram)->use();
      if (tex >= 0) glBindTextureUnit(0, gpu_->texture(tex));
    };
    if (flat && !aux) gpu_->drawFlat(perRange);
    else gpu_->draw(perRange);
    glDisable(GL_POLYGON_OFFSET_FILL);
  };
  const float zero[4] = {0, 0, 0, 0};

  auto lap = [&, last = t0](double& into) mutable {
    if (!spec.timeStages) return;
    glFinish();
    auto now = std::chrono::steady_clock::now();
    into = std::chrono::duration<double, std::milli>(now - last).count();
    last = now;
  };
  ColourFrame out;

  // --- 1. geometry pass ---
  {
    T.geometry->bind();
    T.geometry->drawBuffers({0, 1});
    glClearNamedFramebufferfv(T.geometry->id(), GL_COLOR, 0, zero);
    glClearNamedFramebufferfv(T.geometry->id(), GL_COLOR, 1, zero);
    glClear(GL_DEPTH_BUFFER_BIT);
    if (msaa > 1) glEnable(GL_MULTISAMPLE);
    drawScene(false);
  }
  const Framebuffer* sharp = T.geometry.get();
  if (msaa > 1) {
    blitColour(*T.geometry, 0, *T.resolved, 0);
    blitColour(*T.geometry, 1, *T.resolved, 1);
    T.resolved->drawBuffers({0, 1});
    sharp = T.resolved.get();
  }
  lap(out.geometryMs);

  // --- 2. blur pyramid (half resolution) ---
  glDisable(GL_DEPTH_TEST);
  glBindVertexArray(emptyVao_);
  const float scale = static_cast<float>(H) / kReferenceHeight;
  const bool blurs = st.blur.atLo > 0.f || st.blur.atHi > 0.f;
  auto pass = [&](const Program& p, const Framebuffer& dst, GLuint c, GLuint e) {
    dst.bind();
    p.use();
    glBindTextureUnit(0, c);
    glBindTextureUnit(1, e);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  };
  if (blurs) {
    // Sigma of level k in full-res px: radius k * 8/3 at 720 lines, sigma = radius / 2. Variance
    // bookkeeping in full-res px: a 2x2 box downsample at factor f adds sigma f/4 (half a source
    // texel); the composite's B-spline upsample of a level at factor f > 1 adds 0.577 f. Each level
    // blurs its source by the missing variance so that, after its upsample, it totals the target.
    auto sigmaFull = [&](int k) { return static_cast<float>(k) * kMaxBlurPx / kLevels * scale * 0.5f; };
    auto missing = [](float want, float have) { return std::sqrt(std::max(want * want - have * have, 0.f)); };
    auto log2i = [](int factor) { return factor == 4 ? 2 : factor == 2 ? 1 : 0; };
    const Framebuffer* src = sharp;
    int srcFactor = 1;
    float have = 0.f;
    for (int k = 1; k <= kLevels; ++k) {
      const int f = T.factor[k];
      while (srcFactor < f) {
        const Framebuffer& dst = *T.down[log2i(srcFactor * 2)];
        pass(*down_, dst, src->colour(0).id(), src->colour(1).id());
        have = std::sqrt(have * have + 0.25f * static_cast<float>(srcFactor * srcFactor));
        src = &dst;
        srcFactor *= 2;
      }
      // Upsampling blur: B-spline sigma 0.577 texels, bilinear (tent) 0.408 texels.
      const float bs = f == 1 ? 0.f : (T.cubic[k] ? 0.577f : 0.408f) * static_cast<float>(f);
      const float pre = std::sqrt(std::max(sigmaFull(k) * sigmaFull(k) - bs * bs, have * have));
      if (pre <= have + 1e-3f && src != sharp) {  // nothing left to add
        T.levelSource[k] = src;
        continue;
      }
      const float sigmaTexels = missing(pre, have) / static_cast<float>(f);
      if (sigmaTexels < 0.35f && src != sharp) {
        // The downsample already holds (nearly) this level's blur: use it as the level.
        T.levelSource[k] = src;
        continue;
      }
      const Framebuffer& tmp = *T.scratch[log2i(f)];
      blur_->set("uSigma", std::max(sigmaTexels, 0.3f));
      blur_->set("uDirection", glm::vec2(1.f / static_cast<float>(src->width()), 0.f));
      pass(*blur_, tmp, src->colour(0).id(), src->colour(1).id());
      blur_->set("uDirection", glm::vec2(0.f, 1.f / static_cast<float>(src->height())));
      pass(*blur_, *T.level[k], tmp.colour(0).id(), tmp.colour(1).id());
      have = std::max(pre, have);
      src = T.level[k].get();
      T.levelSource[k] = src;
    }
  }
  lap(out.blurMs);

  // --- 3. composite ---
  GLuint paper = paperTexture(st.paperTexture);
  SF_ASSIGN(const Program* composite, compositeFor(spec.fxaa && msaa == 1, blurs, paper != 0, T.cubic));
  const Program& cp = *composite;
  cp.set("uDesaturation", tf(st.desaturation));
  cp.set("uFade", tf(st.fade));
  // Blur as a position in the pyramid: radius (px at 720 lines) / the radius step between levels.
  cp.set("uBlurLevel", tf(st.blur, static_cast<float>(kLevels) / kMaxBlurPx));
  cp.set("uBackground", st.background);
  cp.set("uTexel", glm::vec2(1.f / static_cast<float>(W), 1.f / static_cast<float>(H)));
  cp.set("uWeakestE", std::min(st.e0, st.e1));
  cp.set("uPaperOpacity", st.paperOpacity);
  float tile = 512.f * st.paperScale * scale;
  cp.set("uPaperScale", glm::vec2(1.f / tile, 1.f / tile));
  T.output->bind();
  cp.use();
  glBindTextureUnit(0, sharp->colour(0).id());
  for (int k = 1; k <= kLevels; ++k) glBindTextureUnit(static_cast<GLuint>(k), blurs ? T.levelSource[k]->colour(0).id() : sharp->colour(0).id());
  glBindTextureUnit(4, sharp->colour(1).id());
  glBindTextureUnit(5, blurs ? T.levelSource[kLevels]->colour(1).id() : sharp->colour(1).id());
  if (paper) glBindTextureUnit(6, paper);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  lap(out.compositeMs);

  cv::Mat rgba = readTexture(T.output->id(), 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, CV_8UC4);
  cv::cvtColor(rgba, out.image, cv::COLOR_RGBA2BGR);
  lap(out.readbackMs);
  out.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  if (spec.readEmphasis) {
    cv::Mat e2 = readTexture(sharp->id(), 1, W, H, GL_RG, GL_FLOAT, CV_32FC2);
    cv::Mat ch[2];
    cv::split(e2, ch);
    out.coverage = ch[1];
    out.emphasis = cv::Mat(H, W, CV_32F);
    const float weakest = std::min(st.e0, st.e1);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        float c = ch[1].at<float>(y, x);
        out.emphasis.at<float>(y, x) = c > 1e-3f ? std::clamp(ch[0].at<float>(y, x) / c, 0.f, 1.f) : weakest;
      }
  }
  if (spec.readLayers) {
    cv::Mat rgba8 = readTexture(sharp->id(), 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, CV_8UC4);
    rgba8.convertTo(out.sharpPremultiplied, CV_32FC4, 1.0 / 255.0);
    cv::Mat e2 = readTexture(sharp->id(), 1, W, H, GL_RG, GL_FLOAT, CV_32FC2);
    cv::extractChannel(e2, out.emphasisTimesCoverage, 0);
  }
  if (spec.readAux) {
    if (!T.aux || T.aux->width() != W || T.aux->height() != H)
      T.aux = std::make_unique<Framebuffer>(W, H, std::vector<GLenum>{GL_RGBA8, GL_RG32F, GL_RGBA32F, GL_R32UI}, true, 1);
    T.aux->bind();
    T.aux->drawBuffers({0, 1, 2, 3});
    const float nan[4] = {NAN, 0, 0, 0};
    const GLuint zeroU[4] = {0, 0, 0, 0};
    glClearNamedFramebufferfv(T.aux->id(), GL_COLOR, 0, zero);
    glClearNamedFramebufferfv(T.aux->id(), GL_COLOR, 1, nan);
    glClearNamedFramebufferfv(T.aux->id(), GL_COLOR, 2, zero);
    glClearNamedFramebufferuiv(T.aux->id(), GL_COLOR, 3, zeroU);
    glClear(GL_DEPTH_BUFFER_BIT);
    drawScene(true);
    cv::Mat e2 = readTexture(T.aux->id(), 1, W, H, GL_RG, GL_FLOAT, CV_32FC2);
    cv::Mat ch[2];
    cv::split(e2, ch);
    out.exactEmphasis = ch[0];
    cv::Mat pos4 = readTexture(T.aux->id(), 2, W, H, GL_RGBA, GL_FLOAT, CV_32FC4);
    cv::cvtColor(pos4, out.positions, cv::COLOR_RGBA2RGB);
    out.ids = readTexture(T.aux->id(), 3, W, H, GL_RED_INTEGER, GL_UNSIGNED_INT, CV_32SC1);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return out;
}

Result<ColourFrame> ColourRenderer::renderOnCpu(const ColourFrameSpec& spec, const glm::mat4& viewProj,
                                               std::chrono::steady_clock::time_point t0) {
  const int W = spec.width, H = spec.height;
  const style::Style& st = spec.style;
  auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
  ColourFrame out;
  out.cpuRaster = true;
  // The triangles into a visibility buffer, shaded once per pixel, then the blur pyramid and the
  // composite: core/render and core/filters, the twins of the GL passes below.
  auto c0 = std::chrono::steady_clock::now();
  rasteriser_.draw(cpuScene_->mesh, viewProj, W, H, vis_);
  auto c1 = std::chrono::steady_clock::now();
  render::ShadeSpec ss{spec.camera, spec.focus, st, spec.componentColours, spec.readAux};
  shading_->shade(*cpuScene_, vis_, ss, layers_);
  auto c2 = std::chrono::steady_clock::now();
  filters::CompositeOptions co;
  co.fxaa = spec.fxaa;
  composite_.run(layers_.sharp, layers_.emphasisTimesCoverage, st, co, out.image);
  auto c3 = std::chrono::steady_clock::now();
  out.rasterMs = ms(c0, c1);
  out.shadeMs = ms(c1, c2);
  if (spec.timeStages) {
    out.geometryMs = ms(t0, c2);
    out.blurMs = composite_.timings().levelsMs;
    out.compositeMs = ms(c2, c3) - out.blurMs;
  }
  out.milliseconds = ms(t0, c3);

  if (spec.readEmphasis) {
    out.coverage = cv::Mat(H, W, CV_32F);
    out.emphasis = cv::Mat(H, W, CV_32F);
    const float weakest = std::min(st.e0, st.e1);
    for (int y = 0; y < H; ++y) {
      const cv::Vec4b* c = layers_.sharp.ptr<cv::Vec4b>(y);
      const float* e = layers_.emphasisTimesCoverage.ptr<float>(y);
      for (int x = 0; x < W; ++x) {
        out.coverage.at<float>(y, x) = c[x][3] ? 1.f : 0.f;
        out.emphasis.at<float>(y, x) = c[x][3] ? std::clamp(e[x], 0.f, 1.f) : weakest;
      }
    }
  }
  if (spec.readLayers) {
    layers_.sharp.convertTo(out.sharpPremultiplied, CV_32FC4, 1.0 / 255.0);
    out.emphasisTimesCoverage = layers_.emphasisTimesCoverage.clone();
  }
  if (spec.readAux) {
    out.exactEmphasis = layers_.exactEmphasis.clone();
    out.positions = layers_.positions.clone();
    out.ids = layers_.ids.clone();
  }
  return out;
}

}  // namespace sf::gl
