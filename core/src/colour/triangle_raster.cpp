#include "sf/colour/triangle_raster.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>

#include <tbb/parallel_for.h>

namespace sf::colour {

namespace {
using ScreenVertex = TriangleRasteriser::ScreenVertex;
using ScreenTriangle = TriangleRasteriser::ScreenTriangle;

constexpr int kSubBits = 8;  // sub-pixel precision of the vertex positions (as llvmpipe)
constexpr double kSub = 1 << kSubBits;
constexpr int kBandRows = 32;
constexpr std::size_t kChunk = 8192;  // triangles binned per task
// Vertices within +-kGuard * w in x and y need no clipping: their fixed-point window coordinates
// stay far inside int64 products.
constexpr float kGuard = 4.f;
constexpr std::uint32_t kClippedBit = 0x80000000u;

enum : std::uint8_t {
  kLeft = 1, kRight = 2, kBelow = 4, kAbove = 8, kNear = 16, kFar = 32,  // outside the frustum
  kGuardBand = 64,                                                       // outside the guard band
  kInvalid = 128,                                                        // not a finite point
};

std::uint8_t outcodeOf(const glm::vec4& c) {
  if (!(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(c.w))) return kInvalid;
  std::uint8_t o = 0;
  if (c.x < -c.w) o |= kLeft;
  if (c.x > c.w) o |= kRight;
  if (c.y < -c.w) o |= kBelow;
  if (c.y > c.w) o |= kAbove;
  if (c.z < -c.w) o |= kNear;
  if (c.z > c.w) o |= kFar;
  if (std::abs(c.x) > kGuard * c.w || std::abs(c.y) > kGuard * c.w) o |= kGuardBand;
  return o;
}

ScreenVertex toScreen(const glm::vec4& c, float W, float H) {
  const float iw = 1.f / c.w;
  return {(c.x * iw * 0.5f + 0.5f) * W, (0.5f - c.y * iw * 0.5f) * H, c.z * iw * 0.5f + 0.5f};
}

double msSince(std::chrono::steady_clock::time_point& t) {
  const auto now = std::chrono::steady_clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - t).count();
  t = now;
  return ms;
}

// Sutherland-Hodgman in clip space against the near plane and the guard band; the pieces are
// fanned into screen triangles.
void clipTriangle(const glm::vec4 c[3], std::uint32_t id, float W, float H, std::vector<ScreenTriangle>& out) {
  glm::vec4 a[9], b[9];
  int n = 3;
  for (int i = 0; i < 3; ++i) a[i] = c[i];
  // Plane distances (inside >= 0): near z + w, and the guard band's four sides.
  auto dist = [](int plane, const glm::vec4& v) {
    switch (plane) {
      case 0: return v.z + v.w;
      case 1: return kGuard * v.w - v.x;
      case 2: return kGuard * v.w + v.x;
      case 3: return kGuard * v.w - v.y;
      default: return kGuard * v.w + v.y;
    }
  };
  for (int plane = 0; plane < 5 && n > 0; ++plane) {
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const glm::vec4& p = a[i];
      const glm::vec4& q = a[(i + 1) % n];
      const float dp = dist(plane, p), dq = dist(plane, q);
      if (dp >= 0.f) b[m++] = p;
      if ((dp >= 0.f) != (dq >= 0.f)) b[m++] = p + (q - p) * (dp / (dp - dq));
    }
    n = m;
    std::copy(b, b + n, a);
  }
  for (int i = 1; i + 1 < n; ++i)
    out.push_back({{toScreen(a[0], W, H), toScreen(a[i], W, H), toScreen(a[i + 1], W, H)}, id});
}

inline std::int64_t floorDiv(std::int64_t a, std::int64_t b) {  // b > 0
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}
inline std::int64_t ceilDiv(std::int64_t a, std::int64_t b) { return -floorDiv(-a, b); }  // b > 0

// Window coordinate -> fixed point, rounded to nearest (an offset keeps the truncation a floor:
// coordinates stay within the guard band, far inside the offset).
inline std::int64_t toFixed(float v) {
  constexpr double kBias = 1073741824.0;
  return static_cast<std::int64_t>(static_cast<double>(v) * kSub + 0.5 + kBias) - static_cast<std::int64_t>(kBias);
}

// 2^(e - 23) for the float exponent e of z > 0: the smallest depth step there (GL's r for a
// float depth buffer).
inline double depthStep(float z) {
  if (!(z > 0.f)) return 0.0;
  const int biased = static_cast<int>((std::bit_cast<std::uint32_t>(z) >> 23) & 0xff) - 23;  // e - 23, biased
  return biased > 0 ? static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(biased) << 23)) : 0.0;
}

// Draws one triangle's rows [rowLo, rowHi] (one band): edge functions in fixed point with a
// consistent fill rule, depth as GL's window depth plus the polygon offset, GL_LESS.
void drawTriangle(const ScreenVertex (&v)[3], std::uint32_t id, int W, int rowLo, int rowHi,
                  const TriangleRasterOptions& opt, float* depth, std::uint32_t* tri) {
  const std::int64_t X[3] = {toFixed(v[0].x), toFixed(v[1].x), toFixed(v[2].x)};
  const std::int64_t Y[3] = {toFixed(v[0].y), toFixed(v[1].y), toFixed(v[2].y)};
  const std::int64_t one = std::int64_t{1} << kSubBits, half = one / 2;
  const std::int64_t ymin = std::min({Y[0], Y[1], Y[2]}), ymax = std::max({Y[0], Y[1], Y[2]});
  // Rows whose centre (k + 1/2) lies in [ymin, ymax] (arithmetic shifts floor).
  const int y0 = static_cast<int>(std::max<std::int64_t>(rowLo, (ymin - half + one - 1) >> kSubBits));
  const int y1 = static_cast<int>(std::min<std::int64_t>(rowHi, (ymax - half) >> kSubBits));
  if (y0 > y1) return;
  const std::int64_t xmin = std::min({X[0], X[1], X[2]}), xmax = std::max({X[0], X[1], X[2]});
  const int x0 = static_cast<int>(std::max<std::int64_t>(0, (xmin - half + one - 1) >> kSubBits));
  const int x1 = static_cast<int>(std::min<std::int64_t>(W - 1, (xmax - half) >> kSubBits));
  if (x0 > x1) return;
  std::int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
  if (area == 0) return;
  int i1 = 1, i2 = 2;
  if (area < 0) {
    std::swap(i1, i2);
    area = -area;
  }
  const int order[3] = {0, i1, i2};

  // E_k(P) = A P.x + B P.y + C > 0 inside, for the edge from vertex order[k] to order[k + 1];
  // pixels exactly on an edge belong to the triangle when the edge runs up the screen, or along
  // it to the right (the two triangles sharing an edge see it in opposite directions).
  std::int64_t A[3], B[3], C[3];
  for (int k = 0; k < 3; ++k) {
    const int a = order[k], b = order[(k + 1) % 3];
    const std::int64_t dx = X[b] - X[a], dy = Y[b] - Y[a];
    A[k] = -dy;
    B[k] = dx;
    C[k] = -dx * Y[a] + dy * X[a];
    const bool inclusive = dy < 0 || (dy == 0 && dx > 0);
    if (!inclusive) C[k] -= 1;  // then E >= 0 <=> E > 0
  }

  // Depth: window depth is affine in window coordinates (from the snapped vertices).
  const double inv = 1.0 / kSub;
  const double px[3] = {static_cast<double>(X[0]) * inv, static_cast<double>(X[1]) * inv, static_cast<double>(X[2]) * inv};
  const double py[3] = {static_cast<double>(Y[0]) * inv, static_cast<double>(Y[1]) * inv, static_cast<double>(Y[2]) * inv};
  const double pz[3] = {v[0].z, v[1].z, v[2].z};
  const double invDet = 1.0 / ((px[1] - px[0]) * (py[2] - py[0]) - (px[2] - px[0]) * (py[1] - py[0]));
  const double dzdx = ((pz[1] - pz[0]) * (py[2] - py[0]) - (pz[2] - pz[0]) * (py[1] - py[0])) * invDet;
  const double dzdy = ((px[1] - px[0]) * (pz[2] - pz[0]) - (px[2] - px[0]) * (pz[1] - pz[0])) * invDet;
  const double zc = pz[0] - dzdx * px[0] - dzdy * py[0];
  // glPolygonOffset on a float depth buffer: factor * max slope + units * 2^(e - 23), e the
  // exponent of the largest depth of the primitive.
  const float zmax = std::max({v[0].z, v[1].z, v[2].z});
  const double offset = opt.offsetFactor * std::max(std::abs(dzdx), std::abs(dzdy)) + opt.offsetUnits * depthStep(zmax);
  // Depth is affine, so a triangle whose vertices lie within [0, 1] needs no per-pixel near/far test.
  const bool zInside = std::min({v[0].z, v[1].z, v[2].z}) >= 0.f && zmax <= 1.f;

  auto fragment = [&](float* drow, std::uint32_t* trow, int x, double z) {
    if (!zInside && (z - offset < 0.0 || z - offset > 1.0)) return;  // beyond the near / far plane
    // The depth test without a branch: with the city's overdraw of 7 its outcome is a coin toss.
    const float zo = static_cast<float>(std::min(z, 1.0)), d = drow[x];
    const bool closer = zo < d;
    drow[x] = closer ? zo : d;
    trow[x] = closer ? id + 1 : trow[x];
  };
  const std::int64_t s0 = A[0] * one, s1 = A[1] * one, s2 = A[2] * one;
  const std::int64_t cx0 = static_cast<std::int64_t>(x0) * one + half;
  const bool wide = x1 - x0 >= 8;
  for (int y = y0; y <= y1; ++y) {
    const std::int64_t cy = static_cast<std::int64_t>(y) * one + half;
    const double zrow = zc + offset + dzdy * (static_cast<double>(y) + 0.5);
    float* drow = depth + static_cast<std::size_t>(y) * static_cast<std::size_t>(W);
    std::uint32_t* trow = tri + static_cast<std::size_t>(y) * static_cast<std::size_t>(W);
    if (wide) {
      // The row's span from the edge equations: E = A (x one + half) + R >= 0 per edge.
      int xl = x0, xr = x1;
      for (int k = 0; k < 3 && xl <= xr; ++k) {
        const std::int64_t R = B[k] * cy + C[k];
        if (A[k] > 0) xl = std::max<std::int64_t>(xl, ceilDiv(ceilDiv(-R, A[k]) - half, one));
        else if (A[k] < 0) xr = std::min<std::int64_t>(xr, floorDiv(floorDiv(R, -A[k]) - half, one));
        else if (R < 0) xr = xl - 1;
      }
      double z = zrow + dzdx * (static_cast<double>(xl) + 0.5);
      for (int x = xl; x <= xr; ++x, z += dzdx) fragment(drow, trow, x, z);
      continue;
    }
    std::int64_t e0 = A[0] * cx0 + B[0] * cy + C[0];
    std::int64_t e1 = A[1] * cx0 + B[1] * cy + C[1];
    std::int64_t e2 = A[2] * cx0 + B[2] * cy + C[2];
    double z = zrow + dzdx * (static_cast<double>(x0) + 0.5);
    bool entered = false;
    for (int x = x0; x <= x1; ++x, e0 += s0, e1 += s1, e2 += s2, z += dzdx) {
      if ((e0 | e1 | e2) < 0) {
        if (entered) break;  // convex: the row's span has ended
        continue;
      }
      entered = true;
      fragment(drow, trow, x, z);
    }
  }
}
}  // namespace

void TriangleRasteriser::draw(const scene::Mesh& mesh, const glm::mat4& viewProj, int width, int height,
                              VisibilityBuffer& out, const TriangleRasterOptions& opt, TriangleRasterStats* stats) {
  auto t = std::chrono::steady_clock::now();
  const std::size_t npix = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  out.width = width;
  out.height = height;
  out.depth.assign(npix, 1.f);
  out.triangle.assign(npix, 0u);
  const float W = static_cast<float>(width), H = static_cast<float>(height);

  // --- 1. vertices to window coordinates, with their outcodes ---
  const std::size_t nv = mesh.positions.size();
  screen_.resize(nv);
  outcode_.resize(nv);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, 16384), [&](const auto& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      const glm::vec4 c = viewProj * glm::vec4(mesh.positions[i], 1.f);
      outcode_[i] = outcodeOf(c);
      screen_[i] = c.w > 0.f ? toScreen(c, W, H) : ScreenVertex{0, 0, 0};
    }
  });
  if (stats) stats->transformMs = msSince(t);

  // --- 2. bin the triangles to bands of rows, in order, per chunk ---
  const std::size_t nt = mesh.triangleCount();
  const int bands = (height + kBandRows - 1) / kBandRows;
  const std::size_t chunks = (nt + kChunk - 1) / kChunk;
  bins_.resize(std::max(bins_.size(), chunks * static_cast<std::size_t>(bands)));
  clipped_.resize(std::max(clipped_.size(), chunks));
  std::vector<std::size_t> drawnPerChunk(chunks, 0), clippedPerChunk(chunks, 0);
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
    std::vector<std::uint32_t>* bins = bins_.data() + c * static_cast<std::size_t>(bands);
    for (int b = 0; b < bands; ++b) bins[b].clear();
    std::vector<ScreenTriangle>& pieces = clipped_[c];
    pieces.clear();
    auto bin = [&](std::uint32_t item, float ylo, float yhi) {
      // Rows whose centres y + 1/2 may lie in [ylo, yhi].
      const int r0 = std::max(0, static_cast<int>(std::floor(ylo - 0.5f)));
      const int r1 = std::min(height - 1, static_cast<int>(std::ceil(yhi - 0.5f)));
      for (int b = r0 / kBandRows; r0 <= r1 && b <= r1 / kBandRows; ++b) bins[b].push_back(item);
    };
    auto touchesCentre = [&](const ScreenVertex& a, const ScreenVertex& b2, const ScreenVertex& d) {
      // A cheap reject of triangles that cover no pixel centre (most of a far city's).
      const float xlo = std::min({a.x, b2.x, d.x}), xhi = std::max({a.x, b2.x, d.x});
      const float ylo = std::min({a.y, b2.y, d.y}), yhi = std::max({a.y, b2.y, d.y});
      return std::floor(xhi - 0.5f + 1e-3f) >= std::ceil(xlo - 0.5f - 1e-3f) && std::floor(yhi - 0.5f + 1e-3f) >= std::ceil(ylo - 0.5f - 1e-3f) &&
             xhi >= 0.f && xlo <= W && yhi >= 0.f && ylo <= H;
    };
    const std::size_t end = std::min(nt, (c + 1) * kChunk);
    for (std::size_t k = c * kChunk; k < end; ++k) {
      const std::uint32_t i0 = mesh.indices[3 * k], i1 = mesh.indices[3 * k + 1], i2 = mesh.indices[3 * k + 2];
      const std::uint8_t o0 = outcode_[i0], o1 = outcode_[i1], o2 = outcode_[i2];
      if ((o0 & o1 & o2 & 0x3f) || ((o0 | o1 | o2) & kInvalid)) continue;  // wholly outside one side, or not finite
      if ((o0 | o1 | o2) & (kNear | kGuardBand)) {
        const glm::vec4 cv[3] = {viewProj * glm::vec4(mesh.positions[i0], 1.f), viewProj * glm::vec4(mesh.positions[i1], 1.f),
                                 viewProj * glm::vec4(mesh.positions[i2], 1.f)};
        const std::size_t first = pieces.size();
        clipTriangle(cv, static_cast<std::uint32_t>(k), W, H, pieces);
        ++clippedPerChunk[c];
        for (std::size_t p = first; p < pieces.size(); ++p) {
          const ScreenTriangle& st = pieces[p];
          if (!touchesCentre(st.v[0], st.v[1], st.v[2])) continue;
          bin(kClippedBit | static_cast<std::uint32_t>(p), std::min({st.v[0].y, st.v[1].y, st.v[2].y}),
              std::max({st.v[0].y, st.v[1].y, st.v[2].y}));
        }
        continue;
      }
      const ScreenVertex &a = screen_[i0], &b2 = screen_[i1], &d = screen_[i2];
      if (!touchesCentre(a, b2, d)) continue;
      ++drawnPerChunk[c];
      bin(static_cast<std::uint32_t>(k), std::min({a.y, b2.y, d.y}), std::max({a.y, b2.y, d.y}));
    }
  });
  if (stats) {
    stats->binMs = msSince(t);
    stats->trianglesDrawn = 0;
    stats->clipped = 0;
    for (std::size_t c = 0; c < chunks; ++c) {
      stats->trianglesDrawn += drawnPerChunk[c];
      stats->clipped += clippedPerChunk[c];
    }
  }

  // --- 3. each band draws its triangles, chunk by chunk, in order ---
  float* depth = out.depth.data();
  std::uint32_t* tri = out.triangle.data();
  tbb::parallel_for(0, bands, [&](int band) {
    const int rowLo = band * kBandRows, rowHi = std::min(height, rowLo + kBandRows) - 1;
    for (std::size_t c = 0; c < chunks; ++c) {
      for (std::uint32_t item : bins_[c * static_cast<std::size_t>(bands) + static_cast<std::size_t>(band)]) {
        if (item & kClippedBit) {
          const ScreenTriangle& st = clipped_[c][item & ~kClippedBit];
          drawTriangle(st.v, st.id, width, rowLo, rowHi, opt, depth, tri);
        } else {
          const ScreenVertex v[3] = {screen_[mesh.indices[3 * item]], screen_[mesh.indices[3 * item + 1]],
                                     screen_[mesh.indices[3 * item + 2]]};
          drawTriangle(v, item, width, rowLo, rowHi, opt, depth, tri);
        }
      }
    }
  });
  if (stats) stats->rasterMs = msSince(t);
}

}  // namespace sf::colour
