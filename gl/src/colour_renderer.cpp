#include "sf/gl/colour_renderer.h"

#include <chrono>
#include <cmath>

#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include "sf/gl/framebuffer.h"
#include "sf/gl/gpu_scene.h"
#include "sf/gl/shader.h"
#include "sf/colour/blur_levels.h"
#include "sf/colour/lighting.h"
#include "sf/colour/paper.h"

namespace sf::gl {

namespace {
constexpr int kLevels = colour::kBlurLevels;  // blurred levels beside the sharp one

// A transfer function as common.glsl's transferFn takes it (colour::transferCoeffs).
glm::vec4 tf(const colour::TransferCoeffs& c) { return {c.scale, c.offset, c.atLo, c.atHi}; }

// E per pixel from the coverage-weighted layers: E * cov / cov where the model covers the pixel
// (any part of it), the weakest emphasis elsewhere.
cv::Mat emphasisOf(const cv::Mat& eTimesCov, const cv::Mat& cov, float weakest) {
  cv::Mat e(eTimesCov.size(), CV_32F);
  for (int y = 0; y < e.rows; ++y) {
    const float* ec = eTimesCov.ptr<float>(y);
    const float* c = cov.ptr<float>(y);
    float* o = e.ptr<float>(y);
    for (int x = 0; x < e.cols; ++x) o[x] = c[x] > 1e-3f ? std::clamp(ec[x] / c[x], 0.f, 1.f) : weakest;
  }
  return e;
}

// A program compiled once per set of #defines.
Result<const Program*> cachedProgram(std::map<std::string, std::unique_ptr<Program>>& cache, const char* vert,
                                     const char* frag, const std::string& defines) {
  auto it = cache.find(defines);
  if (it != cache.end()) return it->second.get();
  SF_ASSIGN(Program p, Program::build(vert, frag, defines));
  auto& slot = cache[defines];
  slot = std::make_unique<Program>(std::move(p));
  return slot.get();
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
  // The sample counts a multisampled RGBA8 target can have here (llvmpipe: 4 only): a request
  // gets the smallest at or above it, as glRenderbufferStorageMultisample allocates.
  GLint counts = 0;
  glGetInternalformativ(GL_RENDERBUFFER, GL_RGBA8, GL_NUM_SAMPLE_COUNTS, 1, &counts);
  r->sampleCounts_.assign(static_cast<std::size_t>(std::max(counts, 0)), 0);
  if (counts > 0) glGetInternalformativ(GL_RENDERBUFFER, GL_RGBA8, GL_SAMPLES, counts, r->sampleCounts_.data());
  return r;
}

unsigned ColourRenderer::sceneDepthFramebuffer() const {
  return targets_ && targets_->msaa == 1 && !lastCpu_ ? targets_->geometry->id() : 0;
}

void ColourRenderer::setScene(const scene::Scene& s) {
  // The GL copy is made on the first frame that draws on GL: a software GL's frames at one sample
  // never need it, and uploading the flat and indexed vertices costs 200 ms for the city there.
  gpu_.reset();
  cpuScene_ = std::make_unique<scene::Scene>();
  cpuScene_->mesh = s.mesh;
  cpuScene_->components = s.components;
  cpuScene_->bounds = s.bounds;
  cpuScene_->textures = s.textures;
  shading_ = std::make_unique<colour::SceneShading>(*cpuScene_);
  lastCpu_ = false;
}

int ColourRenderer::samplesFor(int msaa) const {
  if (msaa <= 1) return 1;
  int best = 0;
  for (int c : sampleCounts_)
    if (c >= msaa && (best == 0 || c < best)) best = c;
  return best ? best : msaa;
}

bool ColourRenderer::cpuRasterFor(const ColourFrameSpec& spec, int msaa) const {
  if (spec.raster == Raster::Gl || (spec.raster == Raster::Auto && !software_)) return false;
  const int samples = samplesFor(msaa);
  return (samples == 1 || samples == 2 || samples == 4) && shading_;
}

Result<const Program*> ColourRenderer::sceneProgram(const std::string& defines) {
  return cachedProgram(scenePrograms_, "scene.vert", "scene_colour.frag", defines);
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
  // The levels as colour::planBlurLevels lays them out (the CPU composite builds the same):
  // each at the coarsest resolution (full, 1/2, 1/4) whose upsampling blur stays below its sigma —
  // a blurred image holds no detail above its cut-off, and llvmpipe pays per texel. 8-bit
  // storage: the levels are blended and quantised to 8 bits at the end anyway.
  const std::vector<GLenum> fmt{GL_RGBA8, GL_RG8};
  auto sizeAt = [&](int f) { return std::pair<int, int>(std::max(1, (w + f - 1) / f), std::max(1, (h + f - 1) / f)); };
  for (int i = 1; i <= 2; ++i) {
    auto [sw, sh] = sizeAt(1 << i);
    t.down[i] = std::make_unique<Framebuffer>(sw, sh, fmt, false, 1);
    t.scratch[i] = std::make_unique<Framebuffer>(sw, sh, fmt, false, 1);
  }
  t.scratch[0] = std::make_unique<Framebuffer>(w, h, fmt, false, 1);
  const colour::BlurLevelPlan plan = colour::planBlurLevels(h);
  for (int k = 1; k <= kLevels; ++k) {
    t.factor[k] = plan.level[k].factor;
    t.cubic[k] = plan.level[k].cubic;
    auto [lw, lh] = sizeAt(t.factor[k]);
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
  return cachedProgram(composites_, "fullscreen.vert", "composite.frag", defines);
}

unsigned ColourRenderer::paperTexture(style::PaperTexture kind) {
  if (auto it = paper_.find(kind); it != paper_.end()) return it->second;
  cv::Mat p = colour::makePaperTexture(kind, 512);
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
  if (!cpuScene_) return Error{"render: no scene uploaded"};
  if (spec.width < 1 || spec.height < 1 || spec.width > 16384 || spec.height > 16384)
    return Error{"render: image size " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                 " is outside 1..16384"};
  if (spec.componentColours.size() != cpuScene_->components.size())
    return Error{"render: one colour per component is needed"};
  GLint maxSamples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  const int msaa = std::clamp(spec.msaa, 1, static_cast<int>(maxSamples));
  auto t0 = std::chrono::steady_clock::now();
  const int W = spec.width, H = spec.height;
  const style::Style& st = spec.style;
  lastCpu_ = cpuRasterFor(spec, msaa);
  if (lastCpu_)
    return renderOnCpu(spec, spec.camera.projection(static_cast<float>(W) / static_cast<float>(H)) * spec.camera.view(), msaa, t0);
  if (!gpu_) gpu_ = std::make_unique<GpuScene>(*cpuScene_, /*withFlat=*/true);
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
  const colour::Lighting lighting = colour::lightingFor(st, cam);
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
  T.geometry->bind();
  T.geometry->drawBuffers({0, 1});
  glClearNamedFramebufferfv(T.geometry->id(), GL_COLOR, 0, zero);
  glClearNamedFramebufferfv(T.geometry->id(), GL_COLOR, 1, zero);
  glClear(GL_DEPTH_BUFFER_BIT);
  if (msaa > 1) glEnable(GL_MULTISAMPLE);
  drawScene(false);
  const Framebuffer* sharp = T.geometry.get();
  if (msaa > 1) {
    blitColour(*T.geometry, 0, *T.resolved, 0);
    blitColour(*T.geometry, 1, *T.resolved, 1);
    T.resolved->drawBuffers({0, 1});
    sharp = T.resolved.get();
  }
  lap(out.geometryMs);

  // On a software GL the blur pyramid and composite run on the CPU (colour::ColourComposite, the
  // same algorithm) from the read-back layers, unless GL was asked for throughout.
  const bool cpuComposite = spec.raster == Raster::Cpu || (spec.raster == Raster::Auto && software_);
  out.cpuComposite = cpuComposite;
  // The sharp layers on the CPU (read once), for the CPU composite and what the caller asked for.
  cv::Mat rgba8, e2;
  if (cpuComposite || spec.readLayers) rgba8 = readTexture(sharp->id(), 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, CV_8UC4);
  if (cpuComposite || spec.readLayers || spec.readEmphasis) e2 = readTexture(sharp->id(), 1, W, H, GL_RG, GL_FLOAT, CV_32FC2);
  if (cpuComposite) {
    lap(out.readbackMs);
    colour::CompositeOptions co;
    co.fxaa = spec.fxaa && msaa == 1;
    composite_.run(rgba8, e2, st, co, out.image);
    if (spec.timeStages) {
      out.blurMs = composite_.timings().levelsMs;
      out.compositeMs = composite_.timings().totalMs - out.blurMs;
    }
  } else {
    // --- 2. blur pyramid (half resolution) ---
    glDisable(GL_DEPTH_TEST);
    glBindVertexArray(emptyVao_);
    const bool blurs = colour::styleBlurs(st.blur);
    auto pass = [&](const Program& p, const Framebuffer& dst, GLuint c, GLuint e) {
      dst.bind();
      p.use();
      glBindTextureUnit(0, c);
      glBindTextureUnit(1, e);
      glDrawArrays(GL_TRIANGLES, 0, 3);
    };
    if (blurs) {
      // colour::planBlurLevels: per level, the 2x2 downsamples before it and the separable
      // Gaussian (the variance still missing) that makes it, or none where a downsample already
      // holds its blur.
      const colour::BlurLevelPlan plan = colour::planBlurLevels(H);
      auto log2i = [](int factor) { return factor == 4 ? 2 : factor == 2 ? 1 : 0; };
      const Framebuffer* src = sharp;
      int srcFactor = 1;
      for (int k = 1; k <= kLevels; ++k) {
        const colour::BlurLevel& L = plan.level[k];
        for (int d = 0; d < L.downsamples; ++d) {
          const Framebuffer& dst = *T.down[log2i(srcFactor * 2)];
          pass(*down_, dst, src->colour(0).id(), src->colour(1).id());
          src = &dst;
          srcFactor *= 2;
        }
        if (L.sigmaTexels > 0.f) {
          const Framebuffer& tmp = *T.scratch[log2i(L.factor)];
          blur_->set("uSigma", L.sigmaTexels);
          blur_->set("uDirection", glm::vec2(1.f / static_cast<float>(src->width()), 0.f));
          pass(*blur_, tmp, src->colour(0).id(), src->colour(1).id());
          blur_->set("uDirection", glm::vec2(0.f, 1.f / static_cast<float>(src->height())));
          pass(*blur_, *T.level[k], tmp.colour(0).id(), tmp.colour(1).id());
          src = T.level[k].get();
        }
        T.levelSource[k] = src;
      }
    }
    lap(out.blurMs);

    // --- 3. composite ---
    GLuint paper = paperTexture(st.paperTexture);
    SF_ASSIGN(const Program* composite, compositeFor(spec.fxaa && msaa == 1, blurs, paper != 0, T.cubic));
    const Program& cp = *composite;
    cp.set("uDesaturation", tf(colour::transferCoeffs(st.desaturation)));
    cp.set("uFade", tf(colour::transferCoeffs(st.fade)));
    // Blur as a position in the pyramid: radius (px at 720 lines) / the radius step between levels.
    cp.set("uBlurLevel", tf(colour::blurLevelCoeffs(st.blur)));
    cp.set("uBackground", st.background);
    cp.set("uTexel", glm::vec2(1.f / static_cast<float>(W), 1.f / static_cast<float>(H)));
    cp.set("uWeakestE", std::min(st.e0, st.e1));
    cp.set("uPaperOpacity", st.paperOpacity);
    const float tile = colour::paperTilePx(H, st.paperScale);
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
  }
  out.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  if (spec.readEmphasis) {
    cv::extractChannel(e2, out.coverage, 1);
    cv::Mat eTimesCov;
    cv::extractChannel(e2, eTimesCov, 0);
    out.emphasis = emphasisOf(eTimesCov, out.coverage, std::min(st.e0, st.e1));
  }
  if (spec.readLayers) {
    rgba8.convertTo(out.sharpPremultiplied, CV_32FC4, 1.0 / 255.0);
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
    cv::extractChannel(readTexture(T.aux->id(), 1, W, H, GL_RG, GL_FLOAT, CV_32FC2), out.exactEmphasis, 0);
    cv::Mat pos4 = readTexture(T.aux->id(), 2, W, H, GL_RGBA, GL_FLOAT, CV_32FC4);
    cv::cvtColor(pos4, out.positions, cv::COLOR_RGBA2RGB);
    out.ids = readTexture(T.aux->id(), 3, W, H, GL_RED_INTEGER, GL_UNSIGNED_INT, CV_32SC1);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return out;
}

namespace {
const std::vector<glm::vec2>& cpuSamplePattern(int samples) {
  // The standard 2x and 4x sample positions (GL's, y up: (0.75, 0.75) (0.25, 0.25), and (0.375,
  // 0.125) (0.875, 0.375) (0.125, 0.625) (0.625, 0.875)), here within the pixel from its top-left,
  // y down. One sample: none (the pixel centre, no resolve).
  static const std::vector<glm::vec2> none, two{{0.75f, 0.25f}, {0.25f, 0.75f}},
      four{{0.375f, 0.875f}, {0.875f, 0.625f}, {0.125f, 0.375f}, {0.625f, 0.125f}};
  return samples <= 1 ? none : samples == 2 ? two : four;
}
}  // namespace

Result<ColourFrame> ColourRenderer::renderOnCpu(const ColourFrameSpec& spec, const glm::mat4& viewProj, int msaa,
                                               std::chrono::steady_clock::time_point t0) {
  const int W = spec.width, H = spec.height;
  const style::Style& st = spec.style;
  auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
  ColourFrame out;
  out.cpuRaster = out.cpuComposite = true;
  // The triangles into a visibility buffer, shaded once per pixel, then the blur pyramid and the
  // composite: core/render and core/filters, the twins of the GL passes below.
  // Raster and shading times, summed over the passes.
  double rasterMs = 0;
  auto raster = [&](const glm::mat4& m, colour::VisibilityBuffer& into) {
    const auto r0 = std::chrono::steady_clock::now();
    rasteriser_.draw(cpuScene_->mesh, m, W, H, into);
    rasterMs += ms(r0, std::chrono::steady_clock::now());
  };
  raster(viewProj, vis_);
  colour::ShadeSpec ss{spec.camera, spec.focus, st, spec.componentColours, spec.readAux};
  const std::vector<glm::vec2>& samples = cpuSamplePattern(samplesFor(msaa));
  // One sample per pixel: the layers are the pass's own. Several: the centre pass above gives the
  // depth (for the line renderer) and the auxiliary layers; each sample position is a pass of its
  // own (the projection shifted by a fraction of a pixel, the view rays through the sample), and
  // the premultiplied layers are averaged — what GL's MSAA resolve does, shaded per sample.
  if (samples.empty() || spec.readAux) shading_->shade(*cpuScene_, vis_, ss, layers_);
  cv::Mat sharp = layers_.sharp, emphasis = layers_.emphasisTimesCoverage;  // CV_32F: coverage from alpha
  if (!samples.empty()) {
    ss.aux = false;
    cv::Mat sumColour(H, W, CV_32SC4, cv::Scalar::all(0)), sumE(H, W, CV_32FC2, cv::Scalar::all(0));
    for (const glm::vec2& o : samples) {
      // Sample o (from the pixel's top-left) lands on the pixel centre when the image moves by
      // (0.5 - o) px: right in x, down in y (NDC y runs up).
      glm::mat4 shift(1.f);
      shift[3][0] = 2.f * (0.5f - o.x) / static_cast<float>(W);
      shift[3][1] = -2.f * (0.5f - o.y) / static_cast<float>(H);
      raster(shift * viewProj, sampleVis_);
      ss.samplePosition = o;
      shading_->shade(*cpuScene_, sampleVis_, ss, sampleLayers_);
      tbb::parallel_for(0, H, [&](int y) {
        const cv::Vec4b* c = sampleLayers_.sharp.ptr<cv::Vec4b>(y);
        const float* e = sampleLayers_.emphasisTimesCoverage.ptr<float>(y);
        cv::Vec4i* sc = sumColour.ptr<cv::Vec4i>(y);
        cv::Vec2f* se = sumE.ptr<cv::Vec2f>(y);
        for (int x = 0; x < W; ++x) {
          sc[x] += cv::Vec4i(c[x][0], c[x][1], c[x][2], c[x][3]);
          se[x] += cv::Vec2f(e[x], c[x][3] ? 1.f : 0.f);
        }
      });
    }
    const int n = static_cast<int>(samples.size());
    sharp.create(H, W, CV_8UC4);
    emphasis = sumE * (1.0 / n);
    tbb::parallel_for(0, H, [&](int y) {
      const cv::Vec4i* sc = sumColour.ptr<cv::Vec4i>(y);
      cv::Vec4b* d = sharp.ptr<cv::Vec4b>(y);
      for (int x = 0; x < W; ++x)
        for (int k = 0; k < 4; ++k) d[x][k] = static_cast<uchar>((sc[x][k] + n / 2) / n);
    });
  }
  auto c2 = std::chrono::steady_clock::now();
  colour::CompositeOptions co;
  co.fxaa = spec.fxaa && samples.empty();
  composite_.run(sharp, emphasis, st, co, out.image);
  auto c3 = std::chrono::steady_clock::now();
  out.rasterMs = rasterMs;
  out.shadeMs = ms(t0, c2) - rasterMs;
  if (spec.timeStages) {
    out.geometryMs = ms(t0, c2);
    out.blurMs = composite_.timings().levelsMs;
    out.compositeMs = ms(c2, c3) - out.blurMs;
  }
  out.milliseconds = ms(t0, c3);

  // E and coverage per pixel: (E * cov, cov) after a resolve, E * cov with coverage from alpha for one sample.
  cv::Mat eTimesCov, cov;
  if (emphasis.channels() == 2) {
    cv::extractChannel(emphasis, eTimesCov, 0);
    cv::extractChannel(emphasis, cov, 1);
  } else {
    eTimesCov = emphasis;
    cv::extractChannel(sharp, cov, 3);
    cov.convertTo(cov, CV_32F, 1.0 / 255.0);
  }
  if (spec.readEmphasis) {
    out.coverage = cov.clone();
    out.emphasis = emphasisOf(eTimesCov, cov, std::min(st.e0, st.e1));
  }
  if (spec.readLayers) {
    sharp.convertTo(out.sharpPremultiplied, CV_32FC4, 1.0 / 255.0);
    out.emphasisTimesCoverage = eTimesCov.clone();
  }
  if (spec.readAux) {
    out.exactEmphasis = layers_.exactEmphasis.clone();
    out.positions = layers_.positions.clone();
    out.ids = layers_.ids.clone();
  }
  return out;
}

}  // namespace sf::gl
