// The GL backend's colour pass (Cole et al. 2006, §3.2) on OpenGL 4.5:
//   stages 1+2 — one geometry draw (MSAA): lit model colour + per-pixel emphasis E, resolved;
//   stage 3 — three Gaussian-blurred copies, each at the coarsest resolution (full, 1/2, 1/4)
//     whose upsampling stays below its sigma (skipped when the style never blurs), then the
//     composite: blur B(E) from the two nearest levels, desaturation D(E), fade F(E), paper.
// An auxiliary single-sample pass returns exact per-pixel E, world positions and component ids.
// The algorithm and its order are core's (sf/frame/renderer.h); this file holds GL only.
#include <chrono>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <opencv2/imgproc.hpp>

#include "backend_gl_impl.h"
#include "sf/colour/blur_levels.h"
#include "sf/colour/lighting.h"
#include "sf/colour/paper.h"
#include "sf/colour/shading_normals.h"
#include "sf/gl/backend_gl.h"
#include "sf/gl/software_gl.h"

namespace sf::gl {

namespace {
constexpr int kLevels = colour::kBlurLevels;  // blurred levels beside the sharp one

// A transfer function as common.glsl's transferFn takes it (colour::transferCoeffs).
glm::vec4 tf(const colour::TransferCoeffs& c) { return {c.scale, c.offset, c.atLo, c.atHi}; }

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
}  // namespace

cv::Mat readTexture(GLuint fbo, int attachment, int w, int h, GLenum format, GLenum type, int cvType) {
  cv::Mat m(h, w, cvType);
  glNamedFramebufferReadBuffer(fbo, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(attachment));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, format, type, m.data);
  cv::flip(m, m, 0);
  return m;
}

void upload(unsigned buf, const void* data, std::size_t bytes) {
  glNamedBufferData(buf, static_cast<GLsizeiptr>(std::max<std::size_t>(bytes, 16)), bytes ? data : nullptr,
                    GL_DYNAMIC_DRAW);
}

struct BackendGL::Targets {
  int w, h, samples;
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
  std::unique_ptr<Framebuffer> output;  // RGBA8 final
  std::unique_ptr<Framebuffer> aux;     // 1 sample: colour, E (RG32F), position, id
  const Framebuffer* sharp() const { return resolved ? resolved.get() : geometry.get(); }
};

Result<std::unique_ptr<frame::Backend>> makeBackendGL(std::unique_ptr<Context> context) {
  return BackendGL::create(std::move(context));
}

BackendGL::~BackendGL() {
  for (auto& [k, t] : paper_) glDeleteTextures(1, &t);
  unsigned bufs[] = {colourSsbo_, focusSsbo_, priVbo_, strokeVbo_, strokeIbo_};
  glDeleteBuffers(7, bufs);
  unsigned vaos[] = {emptyVao_, priVao_, strokeVao_};
  glDeleteVertexArrays(4, vaos);
  if (texArray_) glDeleteTextures(1, &texArray_);
}

Result<std::unique_ptr<frame::Backend>> BackendGL::create(std::unique_ptr<Context> context) {
  std::unique_ptr<BackendGL> r(new BackendGL());
  r->context_ = std::move(context);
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
  // The sample counts a multisampled RGBA8 target can have here (llvmpipe: 4 only): a request
  // gets the smallest at or above it, as glRenderbufferStorageMultisample allocates.
  GLint counts = 0;
  glGetInternalformativ(GL_RENDERBUFFER, GL_RGBA8, GL_NUM_SAMPLE_COUNTS, 1, &counts);
  r->sampleCounts_.assign(static_cast<std::size_t>(std::max(counts, 0)), 0);
  if (counts > 0) glGetInternalformativ(GL_RENDERBUFFER, GL_RGBA8, GL_SAMPLES, counts, r->sampleCounts_.data());
  glGetIntegerv(GL_MAX_SAMPLES, &r->maxSamples_);
  SF_TRY(r->initLines());
  return std::unique_ptr<frame::Backend>(std::move(r));
}

std::string BackendGL::description() const {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string("OpenGL ") + (version ? version : "?") + " (" + (renderer ? renderer : "?") + ")";
}

void BackendGL::setScene(std::shared_ptr<const scene::Scene> s) {
  // The GL copy is made by the first frame: uploading the flat and indexed vertices of the city
  // costs 200 ms on a software GL.
  gpu_.reset();
  cornerAngle_.reset();
  scene_ = std::move(s);
  drawnSamples_ = 0;
}

int BackendGL::samplesFor(int msaa) const {
  const int m = std::clamp(msaa, 1, std::max(1, maxSamples_));
  if (m <= 1) return 1;
  int best = 0;
  for (int c : sampleCounts_)
    if (c >= m && (best == 0 || c < best)) best = c;
  return best ? best : m;
}

Result<const Program*> BackendGL::sceneProgram(const std::string& defines) {
  return cachedProgram(scenePrograms_, "scene.vert", "scene_colour.frag", defines);
}

BackendGL::Targets& BackendGL::targetsFor(int w, int h, int samples) {
  if (targets_ && targets_->w == w && targets_->h == h && targets_->samples == samples) return *targets_;
  targets_ = std::make_unique<Targets>();
  Targets& t = *targets_;
  t.w = w;
  t.h = h;
  t.samples = samples;
  t.geometry = std::make_unique<Framebuffer>(w, h, std::vector<GLenum>{GL_RGBA8, GL_RG16F}, true, samples);
  t.resolved = samples > 1 ? std::make_unique<Framebuffer>(w, h, std::vector<GLenum>{GL_RGBA8, GL_RG16F}, false, 1) : nullptr;
  // The levels as colour::planBlurLevels lays them out (the CPU composite builds the same): each
  // at the coarsest resolution whose upsampling blur stays below its sigma. 8-bit storage: the
  // levels are blended and quantised to 8 bits at the end anyway.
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

Result<const Program*> BackendGL::compositeFor(bool fxaa, bool blur, bool paper, const int cubic[4]) {
  std::string defines;
  if (fxaa) defines += "#define SF_FXAA\n";
  if (blur) defines += "#define SF_BLUR\n";
  if (paper) defines += "#define SF_PAPER\n";
  for (int k = 1; k <= 3; ++k)
    if (blur && cubic[k]) defines += "#define SF_CUBIC" + std::to_string(k) + "\n";
  return cachedProgram(composites_, "fullscreen.vert", "composite.frag", defines);
}

unsigned BackendGL::paperTexture(style::PaperTexture kind) {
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

Status BackendGL::drawVisibility(const frame::View& v) {
  // On GL the geometry is drawn with its shading in one pass (shade()): a GPU redraws it faster
  // than it could store and re-read a visibility buffer.
  if (!scene_) return Error{"render: no scene"};
  view_ = v;
  return okStatus();
}

Status BackendGL::setSceneUniforms(const frame::ShadeInputs& in, const Program* const* programs, int count) {
  if (!gpu_) gpu_ = std::make_unique<GpuScene>(*scene_, /*withFlat=*/true);
  const style::Style& st = *in.style;
  const focus::FocusFrame& focus = *in.focus;
  std::vector<glm::vec4> cols(in.componentColours.size() + 1);
  for (std::size_t i = 0; i < in.componentColours.size(); ++i) cols[i] = glm::vec4(in.componentColours[i], 1.f);
  glNamedBufferData(colourSsbo_, static_cast<GLsizeiptr>(cols.size() * sizeof(glm::vec4)), cols.data(), GL_DYNAMIC_DRAW);
  std::vector<float> foc = focus.componentFocus;
  foc.resize(std::max<std::size_t>(foc.size(), gpu_->componentCount()) + 1, 0.f);
  glNamedBufferData(focusSsbo_, static_cast<GLsizeiptr>(foc.size() * sizeof(float)), foc.data(), GL_DYNAMIC_DRAW);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, colourSsbo_);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, focusSsbo_);
  const colour::Lighting lighting = colour::lightingFor(st, view_.camera);
  const glm::mat4 vp = view_.viewProjection();
  for (int i = 0; i < count; ++i) {
    const Program* sp = programs[i];
    sp->set("uViewProj", vp);
    sp->set("uEye", lighting.eye);
    sp->set("uLightDir", lighting.towardsLight);
    sp->set("uAmbient", lighting.ambient);
    sp->set("uKey", lighting.key);
    sp->set("uFlat", st.shading == style::Shading::Flat ? 1 : 0);
    sp->set("uQuantize", lighting.quantize);
    sp->set("uFocusModel", static_cast<int>(focus.model));
    sp->set("uFocusPoint", focus.point);
    sp->set("uFocusPointPx", focus.pointPx);
    sp->set("uViewDir", focus.viewDir);
    sp->set("uModelDiameter", focus.modelDiameter);
    sp->set("uImageDiameterPx", focus.imageDiameterPx);
    sp->set("uImageHeightPx", static_cast<float>(view_.height));
    sp->set("uEmphasis", glm::vec4(st.d0, st.d1, st.e0, st.e1));
  }
  return okStatus();
}

BackendGL::Vertices BackendGL::verticesFor(const style::Style& st, bool aux) {
  if (st.shading == style::Shading::Auto) {
    if (cornerAngle_ != st.creaseAngleDeg) {
      gpu_->setCornerNormals(colour::shadingNormals(*scene_, st.creaseAngleDeg).corner);
      cornerAngle_ = st.creaseAngleDeg;
    }
    return Vertices::CornerNormals;
  }
  return st.shading == style::Shading::Flat && !aux && gpu_->hasFlat() ? Vertices::FaceNormals : Vertices::Indexed;
}

void BackendGL::drawScene(Vertices v, bool aux, const Program* plain, const Program* textured) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  // The same offset as depth()'s polygons, so that this depth can be shared with the line test.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.f, 1.f);
  auto perRange = [&](int tex) {
    (tex >= 0 && !aux ? textured : plain)->use();
    if (tex >= 0 && !aux) glBindTextureUnit(0, gpu_->texture(tex));
  };
  if (v == Vertices::FaceNormals) gpu_->drawFlat(perRange);
  else if (v == Vertices::CornerNormals) gpu_->drawCorners(perRange);
  else gpu_->draw(perRange);
  glDisable(GL_POLYGON_OFFSET_FILL);
}

Status BackendGL::shade(const frame::ShadeInputs& in, frame::ShadeParts) {
  if (!scene_) return Error{"render: no scene"};
  const int W = view_.width, H = view_.height;
  if (!gpu_) gpu_ = std::make_unique<GpuScene>(*scene_, /*withFlat=*/true);
  Targets& T = targetsFor(W, H, view_.samples);
  const style::Style& st = *in.style;
  // Scene programs for this frame: flat faces lit per vertex (unindexed triangles) or smooth
  // (the file's normals or the per-corner ones, lit per fragment), the focus model compiled in,
  // with and without a texture.
  const Vertices vertices = verticesFor(st, false);
  const bool flat = vertices == Vertices::FaceNormals;
  const std::string common = std::string("#define SF_VERTEX_COLOUR\n") + (flat ? "#define SF_VERTEX_LIGHT\n" : "#define SF_SMOOTH\n") +
                             "#define SF_FOCUS_MODEL " + std::to_string(static_cast<int>(in.focus->model)) + "\n";
  SF_ASSIGN(const Program* plain, sceneProgram(common));
  SF_ASSIGN(const Program* textured, sceneProgram(common + "#define SF_TEXTURE\n"));
  const Program* programs[] = {plain, textured};
  SF_TRY(setSceneUniforms(in, programs, 2));
  const float zero[4] = {0, 0, 0, 0};
  T.geometry->bind();
  T.geometry->drawBuffers({0, 1});
  glClearNamedFramebufferfv(T.geometry->id(), GL_COLOR, 0, zero);
  glClearNamedFramebufferfv(T.geometry->id(), GL_COLOR, 1, zero);
  glClear(GL_DEPTH_BUFFER_BIT);
  if (view_.samples > 1) glEnable(GL_MULTISAMPLE);
  drawScene(vertices, false, plain, textured);
  if (view_.samples > 1) {
    blitColour(*T.geometry, 0, *T.resolved, 0);
    blitColour(*T.geometry, 1, *T.resolved, 1);
    T.resolved->drawBuffers({0, 1});
  }
  glDisable(GL_MULTISAMPLE);
  drawnSamples_ = view_.samples;
  ++counts_.visibilityPasses;
  ++counts_.colourShades;
  ++counts_.emphasisShades;
  return okStatus();
}

Status BackendGL::composite(const style::Style& st, bool fxaa, bool, cv::Mat& bgr) {
  if (!drawnSamples_) return Error{"render: composite before shading"};
  const int W = view_.width, H = view_.height;
  Targets& T = targetsFor(W, H, view_.samples);
  const Framebuffer* sharp = T.sharp();
  // --- blur pyramid ---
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
    ++counts_.colourLevelBuilds;
  }
  // --- composite ---
  GLuint paper = paperTexture(st.paperTexture);
  SF_ASSIGN(const Program* composite, compositeFor(fxaa && view_.samples == 1, blurs, paper != 0, T.cubic));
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
  for (int k = 1; k <= kLevels; ++k)
    glBindTextureUnit(static_cast<GLuint>(k), blurs ? T.levelSource[k]->colour(0).id() : sharp->colour(0).id());
  glBindTextureUnit(4, sharp->colour(1).id());
  glBindTextureUnit(5, blurs ? T.levelSource[kLevels]->colour(1).id() : sharp->colour(1).id());
  if (paper) glBindTextureUnit(6, paper);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  cv::Mat rgba = readTexture(T.output->id(), 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, CV_8UC4);
  cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  ++counts_.composites;
  return okStatus();
}

unsigned BackendGL::singleSampleGeometry() const {
  return drawnSamples_ == 1 && targets_ && targets_->w == view_.width && targets_->h == view_.height
             ? targets_->geometry->id()
             : 0;
}

frame::SharpLayers BackendGL::readSharpLayers() {
  frame::SharpLayers out;
  if (!drawnSamples_) return out;
  const Framebuffer* sharp = targets_->sharp();
  out.colour = readTexture(sharp->id(), 0, view_.width, view_.height, GL_RGBA, GL_UNSIGNED_BYTE, CV_8UC4);
  out.emphasis = readTexture(sharp->id(), 1, view_.width, view_.height, GL_RG, GL_FLOAT, CV_32FC2);
  return out;
}

Result<frame::AuxLayers> BackendGL::readAux(const frame::ShadeInputs& in) {
  if (!scene_) return Error{"render: no scene"};
  const int W = view_.width, H = view_.height;
  SF_ASSIGN(const Program* auxProgram, sceneProgram("#define SF_VERTEX_COLOUR\n#define SF_AUX\n"));
  const Program* programs[] = {auxProgram};
  SF_TRY(setSceneUniforms(in, programs, 1));
  Targets& T = targetsFor(W, H, view_.samples);
  if (!T.aux || T.aux->width() != W || T.aux->height() != H)
    T.aux = std::make_unique<Framebuffer>(W, H, std::vector<GLenum>{GL_RGBA8, GL_RG32F, GL_RGBA32F, GL_R32UI}, true, 1);
  T.aux->bind();
  T.aux->drawBuffers({0, 1, 2, 3});
  const float zero[4] = {0, 0, 0, 0}, nan[4] = {NAN, 0, 0, 0};
  const GLuint zeroU[4] = {0, 0, 0, 0};
  glClearNamedFramebufferfv(T.aux->id(), GL_COLOR, 0, zero);
  glClearNamedFramebufferfv(T.aux->id(), GL_COLOR, 1, nan);
  glClearNamedFramebufferfv(T.aux->id(), GL_COLOR, 2, zero);
  glClearNamedFramebufferuiv(T.aux->id(), GL_COLOR, 3, zeroU);
  glClear(GL_DEPTH_BUFFER_BIT);
  drawScene(verticesFor(*in.style, true), true, auxProgram, auxProgram);
  frame::AuxLayers out;
  cv::extractChannel(readTexture(T.aux->id(), 1, W, H, GL_RG, GL_FLOAT, CV_32FC2), out.exactEmphasis, 0);
  cv::Mat pos4 = readTexture(T.aux->id(), 2, W, H, GL_RGBA, GL_FLOAT, CV_32FC4);
  cv::cvtColor(pos4, out.positions, cv::COLOR_RGBA2RGB);
  out.ids = readTexture(T.aux->id(), 3, W, H, GL_RED_INTEGER, GL_UNSIGNED_INT, CV_32SC1);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return out;
}

}  // namespace sf::gl
