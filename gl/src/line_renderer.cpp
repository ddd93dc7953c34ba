// Cole et al. 2006, §3.2–3.3 on OpenGL 4.5: item buffer, priority buffer and strokes. See
// gl/include/sf/gl/line_renderer.h and docs/lines.md ("GL passes").
#include "sf/gl/line_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <epoxy/gl.h>
#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include "sf/gl/framebuffer.h"
#include "sf/gl/gpu_scene.h"
#include "sf/gl/shader.h"
#include "sf/lines/line_cache.h"
#include "sf/lines/priority.h"
#include "sf/lines/silhouettes.h"
#include "sf/lines/stroke_raster.h"
#include "sf/style/line_textures.h"

namespace sf::gl {

namespace {
constexpr std::uint32_t kRestart = 0xffffffffu;
constexpr float kItemDepthBias = 2e-3f;  // relative view-depth offset of item-buffer lines
constexpr float kItemCullTolerance = kItemDepthBias;  // as the lines' own bias: culling never changes the result
constexpr int kTextureLength = 256, kTextureAcross = 32;

struct ItemVertex {
  glm::vec3 pos;
  std::uint32_t id;
};
// Priority-buffer capsules are drawn from lines::IdCapsule as instance data (a.xy b.xy, ra rb, id).
static_assert(sizeof(lines::IdCapsule) == 28 && offsetof(lines::IdCapsule, ra) == 16 && offsetof(lines::IdCapsule, id) == 24);
struct StrokeVertex {
  glm::vec2 px;
  glm::vec4 shape;  // across, half width, cap, arc
  glm::vec2 look;   // alpha, texture mix
};

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point& t) {
  auto now = Clock::now();
  double ms = std::chrono::duration<double, std::milli>(now - t).count();
  t = now;
  return ms;
}

void upload(unsigned buf, const void* data, std::size_t bytes) {
  glNamedBufferData(buf, static_cast<GLsizeiptr>(std::max<std::size_t>(bytes, 16)), bytes ? data : nullptr,
                    GL_DYNAMIC_DRAW);
}

// 1 for the samples inside the image that may be in front of the polygons: some pixel of the
// sample's 3x3 neighbourhood has window depth `depth` (CV_32F, top row first) at or beyond the
// sample's view depth pulled toward the eye by `tolerance` of itself, or no polygon at all.
std::vector<std::uint8_t> depthCandidates(const lines::ScreenSamples& smp, const cv::Mat& depth, float zn, float zf,
                                          float tolerance) {
  // The 3x3 maximum of the depth, once: then each sample is one look-up, compared in window depth
  // (monotonic in view depth) rather than linearising nine buffer values per sample.
  const int W = depth.cols, H = depth.rows;
  cv::Mat zmax;
  cv::dilate(depth, zmax, cv::Mat::ones(3, 3, CV_8U), {-1, -1}, 1, cv::BORDER_CONSTANT, cv::Scalar(0.0));
  const float a = (zf + zn) / (zf - zn), b = 2.f * zf * zn / (zf - zn);
  std::vector<std::uint8_t> cand(smp.size(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, smp.size(), 8192), [&](const auto& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      const int x = static_cast<int>(std::floor(smp.pixel[i].x)), y = static_cast<int>(std::floor(smp.pixel[i].y));
      if (x < 0 || y < 0 || x >= W || y >= H) continue;  // outside the image: never visible
      const float zv = smp.depth[i] * (1.f - tolerance);
      const float d = zv > 0.f ? 0.5f * (a - b / zv) + 0.5f : 0.f;  // window depth of the biased sample
      const float dm = zmax.at<float>(y, x);
      cand[i] = dm >= 1.f || d <= dm ? 1 : 0;
    }
  });
  return cand;
}

std::vector<std::uint32_t> readIds(const Framebuffer& fb) {
  std::vector<std::uint32_t> out(static_cast<std::size_t>(fb.width()) * static_cast<std::size_t>(fb.height()));
  glNamedFramebufferReadBuffer(fb.id(), GL_COLOR_ATTACHMENT0);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fb.id());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, fb.width(), fb.height(), GL_RED_INTEGER, GL_UNSIGNED_INT, out.data());
  return out;
}

cv::Mat topDown(const std::vector<std::uint32_t>& ids, int w, int h) {
  cv::Mat m(h, w, CV_32SC1);
  for (int y = 0; y < h; ++y)
    std::copy_n(ids.data() + static_cast<std::size_t>(h - 1 - y) * static_cast<std::size_t>(w), w,
                reinterpret_cast<std::uint32_t*>(m.ptr<std::int32_t>(y)));
  return m;
}
}  // namespace

std::uint8_t enabledKinds(const style::Style& st) {
  std::uint8_t m = 0;
  if (st.drawCreases) m |= lines::kCrease | lines::kNonManifold;
  if (st.drawBoundaries) m |= lines::kBoundary;
  if (st.drawBorders) m |= lines::kComponentBorder | lines::kMaterialBorder;
  if (st.drawAuthored) m |= lines::kAuthored;
  return m;
}

LineRenderer::LineRenderer() = default;

LineRenderer::~LineRenderer() {
  unsigned bufs[] = {itemVbo_, itemIbo_, priVbo_, strokeVbo_, strokeIbo_};
  glDeleteBuffers(5, bufs);
  unsigned vaos[] = {itemVao_, priVao_, strokeVao_};
  glDeleteVertexArrays(3, vaos);
  if (texArray_) glDeleteTextures(1, &texArray_);
}

Result<std::unique_ptr<LineRenderer>> LineRenderer::create() {
  std::unique_ptr<LineRenderer> r(new LineRenderer());
  SF_ASSIGN(Program fill, Program::build("scene.vert", "item_fill.frag"));
  SF_ASSIGN(Program line, Program::build("item_line.vert", "item_line.frag"));
  SF_ASSIGN(Program pri, Program::build("priority_segment.vert", "priority_segment.frag"));
  SF_ASSIGN(Program stroke, Program::build("line_stroke.vert", "line_stroke.frag"));
  r->itemFill_ = std::make_unique<Program>(std::move(fill));
  r->itemLine_ = std::make_unique<Program>(std::move(line));
  r->priority_ = std::make_unique<Program>(std::move(pri));
  r->stroke_ = std::make_unique<Program>(std::move(stroke));
  r->softwareGl_ = currentContextIsSoftware();
  unsigned* bufs[] = {&r->itemVbo_, &r->itemIbo_, &r->priVbo_, &r->strokeVbo_, &r->strokeIbo_};
  for (unsigned* b : bufs) glCreateBuffers(1, b);

  // Item lines: position + id.
  glCreateVertexArrays(1, &r->itemVao_);
  glEnableVertexArrayAttrib(r->itemVao_, 0);
  glVertexArrayAttribFormat(r->itemVao_, 0, 3, GL_FLOAT, GL_FALSE, offsetof(ItemVertex, pos));
  glEnableVertexArrayAttrib(r->itemVao_, 1);
  glVertexArrayAttribIFormat(r->itemVao_, 1, 1, GL_UNSIGNED_INT, offsetof(ItemVertex, id));
  glVertexArrayAttribBinding(r->itemVao_, 0, 0);
  glVertexArrayAttribBinding(r->itemVao_, 1, 0);
  glVertexArrayVertexBuffer(r->itemVao_, 0, r->itemVbo_, 0, sizeof(ItemVertex));
  glVertexArrayElementBuffer(r->itemVao_, r->itemIbo_);

  // Priority segments: one instance each.
  glCreateVertexArrays(1, &r->priVao_);
  glVertexArrayVertexBuffer(r->priVao_, 0, r->priVbo_, 0, sizeof(lines::IdCapsule));
  glVertexArrayBindingDivisor(r->priVao_, 0, 1);
  glEnableVertexArrayAttrib(r->priVao_, 0);
  glVertexArrayAttribFormat(r->priVao_, 0, 4, GL_FLOAT, GL_FALSE, offsetof(lines::IdCapsule, a));
  glEnableVertexArrayAttrib(r->priVao_, 1);
  glVertexArrayAttribFormat(r->priVao_, 1, 2, GL_FLOAT, GL_FALSE, offsetof(lines::IdCapsule, ra));
  glEnableVertexArrayAttrib(r->priVao_, 2);
  glVertexArrayAttribIFormat(r->priVao_, 2, 1, GL_UNSIGNED_INT, offsetof(lines::IdCapsule, id));
  for (GLuint a = 0; a < 3; ++a) glVertexArrayAttribBinding(r->priVao_, a, 0);

  // Strokes.
  glCreateVertexArrays(1, &r->strokeVao_);
  glVertexArrayVertexBuffer(r->strokeVao_, 0, r->strokeVbo_, 0, sizeof(StrokeVertex));
  glVertexArrayElementBuffer(r->strokeVao_, r->strokeIbo_);
  glEnableVertexArrayAttrib(r->strokeVao_, 0);
  glVertexArrayAttribFormat(r->strokeVao_, 0, 2, GL_FLOAT, GL_FALSE, offsetof(StrokeVertex, px));
  glEnableVertexArrayAttrib(r->strokeVao_, 1);
  glVertexArrayAttribFormat(r->strokeVao_, 1, 4, GL_FLOAT, GL_FALSE, offsetof(StrokeVertex, shape));
  glEnableVertexArrayAttrib(r->strokeVao_, 2);
  glVertexArrayAttribFormat(r->strokeVao_, 2, 2, GL_FLOAT, GL_FALSE, offsetof(StrokeVertex, look));
  for (GLuint a = 0; a < 3; ++a) glVertexArrayAttribBinding(r->strokeVao_, a, 0);
  return r;
}

const std::vector<lines::StrokeTexture>& LineRenderer::cpuTextures() {
  if (cpuTextures_.empty())
    for (std::size_t l = 0; l < style::lineTextureNames().size(); ++l)
      cpuTextures_.push_back(lines::makeStrokeTexture(style::makeLineTexture(static_cast<style::LineTexture>(l), kTextureLength, kTextureAcross)));
  return cpuTextures_;
}

unsigned LineRenderer::textureArray() {
  if (texArray_) return texArray_;
  const auto& names = style::lineTextureNames();
  const int layers = static_cast<int>(names.size());
  glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &texArray_);
  int levels = 1;
  for (int d = kTextureLength; d > 1; d /= 2) ++levels;
  glTextureStorage3D(texArray_, levels, GL_R8, kTextureLength, kTextureAcross, layers);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int l = 0; l < layers; ++l) {
    cv::Mat t = style::makeLineTexture(static_cast<style::LineTexture>(l), kTextureLength, kTextureAcross);
    glTextureSubImage3D(texArray_, 0, 0, 0, l, kTextureLength, kTextureAcross, 1, GL_RED, GL_UNSIGNED_BYTE, t.data);
  }
  glGenerateTextureMipmap(texArray_);
  glTextureParameteri(texArray_, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTextureParameteri(texArray_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(texArray_, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTextureParameteri(texArray_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return texArray_;
}

void LineRenderer::setScene(const scene::Scene& s, float creaseAngleDeg, const std::filesystem::path& cacheDir) {
  lines::FeatureLineOptions opt;
  opt.creaseAngleDeg = creaseAngleDeg;
  setScene(s, lines::extractFeatureLinesCached(s, opt, cacheDir));
}

void LineRenderer::setScene(const scene::Scene& s, lines::FeatureLines featureLines) {
  // The polygons for the item buffer's own depth pass, uploaded to GL when a frame first needs
  // them: frames given the colour pass's depth (the usual case) never do.
  gpu_.reset();
  polygons_ = std::make_unique<scene::Scene>();
  polygons_->mesh.positions = s.mesh.positions;
  polygons_->mesh.normals = s.mesh.normals;
  polygons_->mesh.componentOfVertex = s.mesh.componentOfVertex;
  polygons_->mesh.indices = s.mesh.indices;
  polygons_->components = s.components;
  for (auto& c : polygons_->components) c.textureIndex = -1;
  polygons_->bounds = s.bounds;
  lines_ = std::move(featureLines);
  activeMask_ = -1;
  resetHistory();
}

void LineRenderer::resetHistory() { history_.state.clear(); }

void LineRenderer::selectPaths(std::uint8_t mask) {
  if (activeMask_ == mask) return;
  activeMask_ = mask;
  const lines::LinePaths& all = lines_.paths;
  active_ = lines::LinePaths{};
  activeOfAll_.assign(all.pathCount(), ~0u);
  for (std::size_t p = 0; p < all.pathCount(); ++p) {
    if (!(all.kinds[p] & mask)) continue;
    activeOfAll_[p] = static_cast<std::uint32_t>(active_.pathCount());
    active_.points.insert(active_.points.end(), all.points.begin() + all.pointStart[p],
                          all.points.begin() + all.pointStart[p + 1]);
    active_.pointStart.push_back(static_cast<std::uint32_t>(active_.points.size()));
    active_.kinds.push_back(all.kinds[p]);
    active_.component.push_back(all.component[p]);
    active_.length3d.push_back(all.length3d[p]);
    active_.closed.push_back(all.closed[p]);
  }
  history_.state.clear();  // path ids changed
}

LineSamples LineRenderer::sample(const LineFrameSpec& spec) {
  LineSamples ls;
  const int W = spec.width, H = spec.height;
  if (W < 1 || H < 1 || W > 16384 || H > 16384) return ls;  // render() reports the size
  const style::Style& st = spec.style;
  const float scale = lineScale(H);
  auto t = Clock::now();
  // Static paths of the enabled kinds, then this view's silhouettes.
  selectPaths(enabledKinds(st));
  if (st.drawSilhouettes && !lines_.silhouette.edges.empty()) ls.silhouettes = lines::findSilhouettes(lines_, spec.camera.eye);
  ls.staticPaths = static_cast<std::uint32_t>(active_.pathCount());
  ls.silhouetteMs = msSince(t);
  lines::SampleOptions so;
  so.spacingPx = std::max(0.5f, st.sampleSpacingPx) * scale;
  so.marginPx = 8.f * scale;
  ls.samples = lines::sampleScreenPaths(active_, spec.camera, W, H, so, 1);
  if (ls.silhouettes.paths.pathCount() > 0)
    lines::appendSamples(ls.samples,
                         lines::sampleScreenPaths(ls.silhouettes.paths, spec.camera, W, H, so, ls.staticPaths + 1));
  ls.sampleMs = msSince(t);
  ls.width = W;
  ls.height = H;
  return ls;
}

Result<LineFrameResult> LineRenderer::render(const LineFrameSpec& spec) { return render(spec, sample(spec)); }

Result<LineFrameResult> LineRenderer::render(const LineFrameSpec& spec, LineSamples prepared) {
  if (!polygons_) return Error{"lines: no scene uploaded"};
  const int W = spec.width, H = spec.height;
  if (W < 1 || H < 1 || W > 16384 || H > 16384)
    return Error{"lines: image size " + std::to_string(W) + "x" + std::to_string(H) + " is outside 1..16384"};
  if (prepared.width != W || prepared.height != H) return Error{"lines: the samples were taken for another image size"};
  const style::Style& st = spec.style;
  const float scale = lineScale(H);
  const bool cpuRaster = spec.idRaster == Raster::Cpu || (spec.idRaster == Raster::Auto && softwareGl_);
  auto t0 = Clock::now(), t = t0;
  LineFrameResult out;
  out.cpuRaster = cpuRaster;

  // --- 1. samples (taken by sample(), perhaps on another thread while the colour pass drew) ---
  const lines::SilhouetteLines sil = std::move(prepared.silhouettes);
  const std::uint32_t Ns = prepared.staticPaths;
  out.samples = std::move(prepared.samples);
  out.silhouetteMs = prepared.silhouetteMs;
  out.sampleMs = prepared.sampleMs;
  out.staticPaths = Ns;
  out.silhouettePaths = sil.paths.pathCount();
  const lines::ScreenSamples& smp = out.samples;
  const std::size_t N = smp.size();

  // --- 2. item buffer ---
  if (!itemFbo_ || itemFbo_->width() != W || itemFbo_->height() != H) {
    itemFbo_ = std::make_unique<Framebuffer>(W, H, std::vector<GLenum>{GL_R32UI}, true, 1);
    priorityFbo_ = std::make_unique<Framebuffer>(W, H, std::vector<GLenum>{GL_R32UI}, false, 1);
    strokeFbo_ = std::make_unique<Framebuffer>(W, H, std::vector<GLenum>{GL_R8}, false, 1);
  }
  const glm::mat4 vp = spec.camera.projection(static_cast<float>(W) / static_cast<float>(H)) * spec.camera.view();
  const GLuint zeroU[4] = {0, 0, 0, 0};
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDisable(GL_MULTISAMPLE);
  // The polygons' window depth, top row first: the colour pass's CPU depth as it stands, or GL's
  // (copied from the colour pass, or drawn here) read back.
  cv::Mat depth;
  const bool depthOnCpu = cpuRaster && spec.sceneDepth && !spec.sceneDepthFramebuffer;
  if (depthOnCpu) {
    depth = cv::Mat(H, W, CV_32F, const_cast<float*>(spec.sceneDepth));
  } else {
    itemFbo_->bind();
    glClearNamedFramebufferuiv(itemFbo_->id(), GL_COLOR, 0, zeroU);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    if (spec.sceneDepthFramebuffer) {
      // The colour pass drew the same polygons with the same offset: copy its depth.
      glBlitNamedFramebuffer(spec.sceneDepthFramebuffer, itemFbo_->id(), 0, 0, W, H, 0, 0, W, H,
                             GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    } else {
      glClear(GL_DEPTH_BUFFER_BIT);
      glDepthFunc(GL_LESS);
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(1.f, 1.f);
      itemFill_->set("uViewProj", vp);
      itemFill_->use();
      if (!gpu_) gpu_ = std::make_unique<GpuScene>(*polygons_);
      gpu_->draw([](int) {});
      glDisable(GL_POLYGON_OFFSET_FILL);
    }
    depth.create(H, W, CV_32F);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, itemFbo_->id());
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data);
    cv::flip(depth, depth, 0);
  }
  // Cull before drawing lines. A sample none of whose 3x3 neighbourhood lies behind it in the
  // polygons' depth (with the lines' own bias as tolerance) is hidden; a segment between two
  // hidden samples can neither be seen nor hide a line that is seen (that line would pass the
  // same depth test there). So only segments touching a candidate sample are drawn: in a framed
  // city most of every path is hidden, and llvmpipe pays per line pixel.
  out.itemFillMs = msSince(t);
  const std::vector<std::uint8_t> candidate = depthCandidates(smp, depth, spec.camera.nearPlane,
                                                              spec.camera.farPlane, kItemCullTolerance);
  out.itemCandidates = 0;
  for (std::uint8_t c : candidate) out.itemCandidates += c;
  out.itemPaths = 0;
  out.itemSegments = 0;
  std::vector<std::uint8_t> pathDrawn(smp.pathCount(), 0);
  lines::ItemBufferOptions io;
  // 1-px lines (GL's, or the CPU's drawn the same way): the diamond-exit rule may pick the next row.
  io.neighbourhoodRadius = 1;
  if (cpuRaster) {
    // The lines between consecutive samples, 1 px as GL draws them, depth-tested against the
    // polygons' view depth as the GL lines are: pulled toward the eye by the bias, nearest wins
    // (and later wins ties, as GL_LEQUAL in draw order).
    cv::Mat zview(H, W, CV_32FC1);
    const float zn = spec.camera.nearPlane, zf = spec.camera.farPlane;
    tbb::parallel_for(0, H, [&](int y) {
      const float* src = depth.ptr<float>(y);
      float* dst = zview.ptr<float>(y);
      for (int x = 0; x < W; ++x)
        dst[x] = src[x] >= 1.f ? std::numeric_limits<float>::infinity()
                               : 2.f * zn * zf / (zf + zn - (2.f * src[x] - 1.f) * (zf - zn));
    });
    std::vector<lines::DepthLine> segments;
    segments.reserve(N / 2);
    const float bias = 1.f - kItemDepthBias;
    for (std::size_t p = 0; p < smp.pathCount(); ++p) {
      const std::uint32_t b = smp.pathSampleStart[p], e = smp.pathSampleStart[p + 1];
      bool any = false;
      for (std::uint32_t i = b; i + 1 < e; ++i) {
        if ((smp.flags[i + 1] & lines::kSampleBreakBefore) || !(candidate[i] | candidate[i + 1])) continue;
        segments.push_back({smp.pixel[i], smp.pixel[i + 1], smp.depth[i] * bias, smp.depth[i + 1] * bias, smp.pathId[i]});
        any = true;
      }
      out.itemPaths += any;
      pathDrawn[p] = any;
    }
    out.itemSegments = segments.size();
    out.itemCullMs = msSince(t);
    cv::Mat item = cv::Mat::zeros(H, W, CV_32SC1);
    lines::drawDepthTestedLines(item, zview, segments);
    out.itemLinesMs = msSince(t);
    io.pathsDrawn = pathDrawn;
    out.visible = lines::testItemBuffer(smp, lines::viewOf(item), io);
    if (spec.keepBuffers) out.itemIds = item;
  } else {
    std::vector<ItemVertex> itemVerts;
    std::vector<std::uint32_t> itemIdx;
    itemVerts.reserve(N / 4);
    itemIdx.reserve(N / 4);
    for (std::size_t p = 0; p < smp.pathCount(); ++p) {
      const std::uint32_t b = smp.pathSampleStart[p], e = smp.pathSampleStart[p + 1];
      // Segment (i, i + 1) is drawn when it touches a candidate. Samples between two path
      // vertices lie on one straight 3D edge, so a strip only needs its ends and the vertices
      // (corner samples) between: llvmpipe pays per line primitive too.
      auto drawn = [&](std::uint32_t i) {
        return i + 1 < e && !(smp.flags[i + 1] & lines::kSampleBreakBefore) && (candidate[i] | candidate[i + 1]);
      };
      bool any = false, open = false;  // open: a strip is being emitted
      for (std::uint32_t i = b; i < e; ++i) {
        if (drawn(i)) {
          if (!open) {
            itemIdx.push_back(static_cast<std::uint32_t>(itemVerts.size()));
            itemVerts.push_back({smp.world[i], smp.pathId[i]});
            open = any = true;
          }
          if ((smp.flags[i + 1] & lines::kSampleCorner) || !drawn(i + 1)) {
            itemIdx.push_back(static_cast<std::uint32_t>(itemVerts.size()));
            itemVerts.push_back({smp.world[i + 1], smp.pathId[i + 1]});
            ++out.itemSegments;
          }
        } else if (open) {
          itemIdx.push_back(kRestart);
          open = false;
        }
      }
      if (open) itemIdx.push_back(kRestart);
      out.itemPaths += any;
      pathDrawn[p] = any;
    }
    out.itemCullMs = msSince(t);
    glDepthFunc(GL_LEQUAL);
    itemLine_->set("uViewProj", vp);
    itemLine_->set("uEye", spec.camera.eye);
    itemLine_->set("uBias", kItemDepthBias);
    itemLine_->use();
    glEnable(GL_PRIMITIVE_RESTART_FIXED_INDEX);
    glBindVertexArray(itemVao_);
    if (!itemIdx.empty()) {
      upload(itemVbo_, itemVerts.data(), itemVerts.size() * sizeof(ItemVertex));
      upload(itemIbo_, itemIdx.data(), itemIdx.size() * 4);
      glDrawElements(GL_LINE_STRIP, static_cast<GLsizei>(itemIdx.size()), GL_UNSIGNED_INT, nullptr);
    }
    glDisable(GL_PRIMITIVE_RESTART_FIXED_INDEX);
    glDisable(GL_DEPTH_TEST);
    std::vector<std::uint32_t> item = readIds(*itemFbo_);
    out.itemLinesMs = msSince(t);
    io.pathsDrawn = pathDrawn;
    out.visible = lines::testItemBuffer(smp, lines::viewOf(item, W, H, true), io);
    if (spec.keepBuffers) out.itemIds = topDown(item, W, H);
  }
  glDisable(GL_DEPTH_TEST);
  out.itemMs = out.itemFillMs + out.itemCullMs + out.itemLinesMs;
  out.itemTestMs = msSince(t);

  // --- 3. emphasis, priority, priority buffer ---
  const focus::EmphasisParams ep{st.d0, st.d1, st.e0, st.e1};
  out.emphasis.assign(N, 0.f);
  out.priorityWidthPx.assign(N, 1.f);
  auto componentOf = [&](std::uint32_t id) -> std::uint32_t {
    const std::uint32_t p = id - 1;
    return p < Ns ? active_.component[p] : sil.paths.component[p - Ns];
  };
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, N, 8192), [&](const auto& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      if (!out.visible[i]) continue;
      const float E = focus::emphasis(focus::focusValue(spec.focus, smp.world[i], smp.pixel[i], componentOf(smp.pathId[i])), ep);
      out.emphasis[i] = E;
      out.priorityWidthPx[i] = std::max(0.f, st.lineDensity(E)) * scale;
    }
  });
  {
    lines::LinePaths meta;  // kinds and lengths only: what computePriority reads
    meta.kinds = active_.kinds;
    meta.length3d = active_.length3d;
    meta.kinds.insert(meta.kinds.end(), sil.paths.kinds.begin(), sil.paths.kinds.end());
    meta.length3d.insert(meta.length3d.end(), sil.paths.length3d.begin(), sil.paths.length3d.end());
    std::vector<std::uint8_t> frameKinds(meta.kinds.size(), 0);
    for (std::size_t p = 0; p < sil.staticOnSilhouette.size() && p < activeOfAll_.size(); ++p)
      if (activeOfAll_[p] != ~0u) frameKinds[activeOfAll_[p]] = sil.staticOnSilhouette[p];
    lines::PriorityOptions po;
    po.rule = st.linePriority == style::LinePriority::SilhouettesFirst ? lines::PriorityRule::SilhouettesBoundariesFirst
                                                     : lines::PriorityRule::Length3d;
    out.priority = lines::computePriority(meta, po, frameKinds);
  }
  // Visible segments as capsules, lowest priority first. Consecutive segments that are collinear
  // (within 0.05 px) and whose widths stay linear (within 0.1 px) merge into one capsule, up to
  // 64 px: the pixels covered are the same, and llvmpipe shades each pixel once instead of about
  // width / spacing times.
  std::vector<std::uint32_t> visiblePaths;
  for (std::size_t p = 0; p < smp.pathCount(); ++p)
    for (std::uint32_t i = smp.pathSampleStart[p]; i < smp.pathSampleStart[p + 1]; ++i)
      if (out.visible[i]) {
        visiblePaths.push_back(static_cast<std::uint32_t>(p));
        break;
      }
  std::stable_sort(visiblePaths.begin(), visiblePaths.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return out.priority[a] < out.priority[b]; });
  out.drawOrder = visiblePaths;
  std::vector<lines::IdCapsule> segs;
  segs.reserve(N / 8);
  auto radius = [&](std::uint32_t i) { return 0.5f * std::max(out.priorityWidthPx[i], 1.f); };
  auto joined = [&](std::uint32_t i) {  // sample i and i + 1 form a drawn segment
    return i + 1 < N && !(smp.flags[i + 1] & lines::kSampleBreakBefore) && out.visible[i] && out.visible[i + 1] &&
           smp.pathId[i + 1] == smp.pathId[i];
  };
  for (std::uint32_t p : out.drawOrder) {
    const std::uint32_t b = smp.pathSampleStart[p], e = smp.pathSampleStart[p + 1];
    std::uint32_t i = b;
    while (i + 1 < e) {
      if (!joined(i)) {
        ++i;
        continue;
      }
      std::uint32_t j = i + 1;  // the capsule spans samples i..j
      while (j + 1 < e && joined(j)) {
        const glm::vec2 a = smp.pixel[i], c = smp.pixel[j + 1];
        const glm::vec2 d = c - a;
        const float len = glm::length(d);
        if (len > 64.f) break;
        bool ok = len > 1e-4f;
        for (std::uint32_t k = i + 1; k <= j && ok; ++k) {
          const glm::vec2 q = smp.pixel[k] - a;
          const float u = glm::dot(q, d) / (len * len);
          const float off = std::abs(q.x * d.y - q.y * d.x) / len;
          const float rLin = radius(i) + (radius(j + 1) - radius(i)) * u;
          ok = u > 0.f && u < 1.f && off < 0.05f && std::abs(rLin - radius(k)) < 0.05f;
        }
        if (!ok) break;
        ++j;
      }
      segs.push_back({smp.pixel[i], smp.pixel[j], radius(i), radius(j), smp.firstPathId + p});
      i = j;
    }
  }
  out.prioritySegments = segs.size();
  std::vector<std::uint32_t> priGl;
  cv::Mat priCpu;
  if (cpuRaster) {
    priCpu = cv::Mat::zeros(H, W, CV_32SC1);
    lines::drawCapsules(priCpu, segs);
    if (spec.keepBuffers) out.priorityIds = priCpu;
  } else {
    priorityFbo_->bind();
    glClearNamedFramebufferuiv(priorityFbo_->id(), GL_COLOR, 0, zeroU);
    if (!segs.empty()) {
      upload(priVbo_, segs.data(), segs.size() * sizeof(lines::IdCapsule));
      priority_->set("uSize", glm::vec2(static_cast<float>(W), static_cast<float>(H)));
      priority_->use();
      glBindVertexArray(priVao_);
      glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(segs.size()));
    }
    priGl = readIds(*priorityFbo_);
    if (spec.keepBuffers) out.priorityIds = topDown(priGl, W, H);
  }
  const lines::IdImageView priView = cpuRaster ? lines::viewOf(priCpu) : lines::viewOf(priGl, W, H, true);
  out.priorityMs = msSince(t);

  lines::DensityOptions dopt;
  {
    // The window scales with the image like every pixel-sized parameter; kept odd.
    const int w = static_cast<int>(std::lround(static_cast<float>(st.densityWindowPx) * scale));
    dopt.windowPx = std::max(3, w | 1);
  }
  dopt.minWidthPx = 1.f;
  out.v = lines::degreeOfVisibility(smp, out.visible, out.priorityWidthPx, priView, dopt);
  if (st.lineHysteresis && spec.temporal) {
    // Only static paths keep their id from frame to frame: silhouettes start fresh every frame.
    if (history_.state.size() > Ns) history_.state.resize(Ns);
    history_.apply(smp, out.v);
  }
  std::vector<std::uint8_t> drawable(N, 0);
  for (std::size_t i = 0; i < N; ++i) drawable[i] = out.visible[i] && out.v[i] > spec.minVisibility;
  out.runs = lines::visibleRuns(smp, drawable, 2);
  out.densityMs = msSince(t);

  // --- 4. strokes ---
  // Per run, its centre line with the effects' values: [overshoot point] samples [overshoot
  // point]. Then drawn by the GL pass (strips: each point a pair of vertices, a cap pair at each
  // end, runs joined by primitive restart) or by the CPU (lines::drawStrokes), as the ID buffers.
  const std::size_t R = out.runs.size();
  std::vector<std::uint32_t> firstPoint(R + 1, 0);
  for (std::size_t k = 0; k < R; ++k) firstPoint[k + 1] = firstPoint[k] + (out.runs[k].last - out.runs[k].first + 1 + 2);
  std::vector<lines::StrokePoint> points(firstPoint[R]);
  std::vector<std::uint32_t> pcount(R, 0);
  if (spec.wantStrokes) out.strokes.assign(R, {});
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, R, 256), [&](const auto& rr) {
    struct Pt {
      glm::vec2 p;
      float E, v, arc;
    };
    std::vector<Pt> pts;
    for (std::size_t k = rr.begin(); k < rr.end(); ++k) {
      const lines::SampleRun& run = out.runs[k];
      pts.clear();
      for (std::uint32_t i = run.first; i <= run.last; ++i) {
        if (!pts.empty() && glm::distance(pts.back().p, smp.pixel[i]) < 1e-3f) continue;
        pts.push_back({smp.pixel[i], out.emphasis[i], out.v[i], smp.arcPx[i]});
      }
      if (pts.size() < 2) continue;
      // Overshoot: path ends (not ends made by occlusion) extend along their tangent, by at most a
      // third of the run's screen length (tiny details would otherwise grow whiskers).
      const float maxOvershoot = (smp.arcPx[run.last] - smp.arcPx[run.first]) / 3.f;
      const bool pathStart = run.first == smp.begin(run.pathId), pathEnd = run.last + 1 == smp.end(run.pathId);
      if (pathStart) {
        const float os = std::min(std::max(0.f, st.lineOvershoot(pts.front().E)) * scale, maxOvershoot);
        if (os > 0.05f) {
          glm::vec2 d = glm::normalize(pts[0].p - pts[1].p);
          Pt q = pts.front();
          q.p += d * os;
          q.arc -= os;
          pts.insert(pts.begin(), q);
        }
      }
      if (pathEnd) {
        const float os = std::min(std::max(0.f, st.lineOvershoot(pts.back().E)) * scale, maxOvershoot);
        if (os > 0.05f) {
          const std::size_t n = pts.size();
          glm::vec2 d = glm::normalize(pts[n - 1].p - pts[n - 2].p);
          Pt q = pts.back();
          q.p += d * os;
          q.arc += os;
          pts.push_back(q);
        }
      }
      lines::StrokePoint* po = points.data() + firstPoint[k];
      io::SvgStroke* svg = spec.wantStrokes ? &out.strokes[k] : nullptr;
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const Pt& q = pts[i];
        const float hw = 0.5f * std::max(0.f, st.lineWidth(q.E)) * scale;
        const float alpha = std::clamp(st.lineOpacity(q.E), 0.f, 1.f) * std::clamp(q.v, 0.f, 1.f);
        const float mix = std::clamp(st.lineTexture(q.E), 0.f, 1.f);
        po[i] = {q.p, hw, alpha, mix, q.arc};
        if (svg) {
          svg->points.push_back(q.p);
          svg->widthPx.push_back(2.f * hw);
          svg->opacity.push_back(alpha);
        }
      }
      pcount[k] = static_cast<std::uint32_t>(pts.size());
    }
  });
  const int strong = static_cast<int>(st.lineTextureStrong);
  const int weak = static_cast<int>(st.lineTextureWeak);
  const float periodPx = style::kLineTexturePeriodPx * scale;
  if (cpuRaster) {
    // The strokes' points, packed (runs of fewer than two points dropped).
    std::vector<lines::StrokePoint> packed;
    std::vector<std::uint32_t> start{0};
    packed.reserve(points.size());
    for (std::size_t k = 0; k < R; ++k) {
      if (pcount[k] < 2) continue;
      packed.insert(packed.end(), points.begin() + firstPoint[k], points.begin() + firstPoint[k] + pcount[k]);
      start.push_back(static_cast<std::uint32_t>(packed.size()));
    }
    out.strokeVertices = 2 * packed.size();
    const auto& textures = cpuTextures();
    lines::StrokeLook look{&textures[static_cast<std::size_t>(strong)], &textures[static_cast<std::size_t>(weak)], periodPx};
    out.coverage = cv::Mat::zeros(H, W, CV_8UC1);
    lines::drawStrokes(out.coverage, packed, start, look);
  } else {
    std::vector<StrokeVertex> verts;
    std::vector<std::uint32_t> idx;
    verts.reserve(2 * points.size() + 4 * R);
    idx.reserve(2 * points.size() + 5 * R);
    for (std::size_t k = 0; k < R; ++k) {
      const std::size_t n = pcount[k];
      if (n < 2) continue;
      const lines::StrokePoint* pts = points.data() + firstPoint[k];
      auto push = [&](glm::vec2 at, float across, float hw, float cap, float arc, float alpha, float mix) {
        idx.push_back(static_cast<std::uint32_t>(verts.size()));
        verts.push_back({at, glm::vec4(across, hw, cap, arc), glm::vec2(alpha, mix)});
      };
      for (std::size_t i = 0; i < n; ++i) {
        const lines::StrokePoint& q = pts[i];
        const float hw = q.halfWidth;
        // Geometry covers the anti-aliased fringe: coverage reaches zero half a pixel past the edge.
        const float ext = std::max(hw, 0.5f) + 0.6f;
        const glm::vec2 dIn = i > 0 ? glm::normalize(q.p - pts[i - 1].p) : glm::normalize(pts[1].p - q.p);
        const glm::vec2 dOut = i + 1 < n ? glm::normalize(pts[i + 1].p - q.p) : dIn;
        glm::vec2 tng = dIn + dOut;
        tng = glm::dot(tng, tng) > 1e-8f ? glm::normalize(tng) : dOut;
        const glm::vec2 nrm(-tng.y, tng.x);
        // Miter: the offset vertex keeps distance `ext` from both neighbouring segments.
        const float cosHalf = std::max(0.5f, std::abs(glm::dot(nrm, glm::vec2(-dOut.y, dOut.x))));
        if (i == 0) {  // start cap
          const glm::vec2 c = q.p - dOut * ext, cn(-dOut.y, dOut.x);
          push(c - cn * ext, -ext, hw, ext, q.arcPx - ext, q.alpha, q.textureMix);
          push(c + cn * ext, ext, hw, ext, q.arcPx - ext, q.alpha, q.textureMix);
        }
        const glm::vec2 miterN = nrm / cosHalf;
        push(q.p - miterN * ext, -ext, hw, 0.f, q.arcPx, q.alpha, q.textureMix);
        push(q.p + miterN * ext, ext, hw, 0.f, q.arcPx, q.alpha, q.textureMix);
        if (i + 1 == n) {  // end cap
          const glm::vec2 c = q.p + dIn * ext, cn(-dIn.y, dIn.x);
          push(c - cn * ext, -ext, hw, ext, q.arcPx + ext, q.alpha, q.textureMix);
          push(c + cn * ext, ext, hw, ext, q.arcPx + ext, q.alpha, q.textureMix);
        }
      }
      idx.push_back(kRestart);
    }
    out.strokeVertices = verts.size();
    strokeFbo_->bind();
    const float zero[4] = {0, 0, 0, 0};
    glClearNamedFramebufferfv(strokeFbo_->id(), GL_COLOR, 0, zero);
    if (!idx.empty()) {
      upload(strokeVbo_, verts.data(), verts.size() * sizeof(StrokeVertex));
      upload(strokeIbo_, idx.data(), idx.size() * 4);
      stroke_->set("uSize", glm::vec2(static_cast<float>(W), static_cast<float>(H)));
      stroke_->set("uLayerStrong", static_cast<float>(strong));
      stroke_->set("uLayerWeak", static_cast<float>(weak));
      stroke_->set("uPeriodPx", periodPx);
      stroke_->set("uTexels", glm::vec2(static_cast<float>(kTextureLength), static_cast<float>(kTextureAcross)));
      stroke_->set("uTextures", 0);
      glBindTextureUnit(0, textureArray());
      stroke_->use();
      glEnable(GL_BLEND);
      glBlendEquation(GL_MAX);
      glEnable(GL_PRIMITIVE_RESTART_FIXED_INDEX);
      glBindVertexArray(strokeVao_);
      glDrawElements(GL_TRIANGLE_STRIP, static_cast<GLsizei>(idx.size()), GL_UNSIGNED_INT, nullptr);
      glDisable(GL_PRIMITIVE_RESTART_FIXED_INDEX);
      glBlendEquation(GL_FUNC_ADD);
      glDisable(GL_BLEND);
    }
    out.coverage = cv::Mat(H, W, CV_8UC1);
    glNamedFramebufferReadBuffer(strokeFbo_->id(), GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, strokeFbo_->id());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_RED, GL_UNSIGNED_BYTE, out.coverage.data);
    cv::flip(out.coverage, out.coverage, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindVertexArray(0);
  }
  out.strokeMs = msSince(t);
  out.milliseconds = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  return out;
}

}  // namespace sf::gl
