// Cole et al. 2006, §3.3: line paths — feature edges chained into polylines through vertices
// where the line continues smoothly (turning angle below ChainOptions::maxTurnDeg).
#include "sf/lines/chain_paths.h"

#include <algorithm>
#include <cmath>

#include "sf/base/check.h"

namespace sf::lines {

namespace {
constexpr std::uint32_t kNone = ~0u;

struct Edge {
  std::uint32_t a, b;  // local (compacted) vertex ids, a < b
  std::uint8_t kind;
  std::uint32_t component;
};
}  // namespace

LinePaths chainEdges(std::span<const FeatureEdge> edges, std::span<const glm::vec3> vertices,
                     const ChainOptions& opt, std::vector<std::uint32_t>* pathOfEdge) {
  LinePaths out;
  if (pathOfEdge) pathOfEdge->assign(edges.size(), kNone);

  // 1. Canonical (min, max) edges, sorted; duplicates collapse with their kinds OR-ed.
  struct Keyed {
    std::uint64_t key;
    std::uint32_t component;
    std::uint32_t input;
  };
  std::vector<Keyed> keyed;
  keyed.reserve(edges.size());
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const FeatureEdge& e = edges[i];
    SF_CHECK_LT(std::max(e.v0, e.v1), vertices.size());
    if (e.v0 == e.v1 || vertices[e.v0] == vertices[e.v1]) continue;
    const std::uint32_t a = std::min(e.v0, e.v1), b = std::max(e.v0, e.v1);
    keyed.push_back({(std::uint64_t{a} << 32) | b, e.component, static_cast<std::uint32_t>(i)});
  }
  std::sort(keyed.begin(), keyed.end(), [](const Keyed& x, const Keyed& y) {
    return x.key != y.key ? x.key < y.key : (x.component != y.component ? x.component < y.component : x.input < y.input);
  });
  std::vector<Edge> unique;
  std::vector<std::uint32_t> uniqueOfKeyed(keyed.size());
  for (std::size_t i = 0; i < keyed.size(); ++i) {
    if (unique.empty() || keyed[i].key != keyed[i - 1].key) {
      unique.push_back({static_cast<std::uint32_t>(keyed[i].key >> 32),
                        static_cast<std::uint32_t>(keyed[i].key & 0xffffffffu), 0, keyed[i].component});
    }
    unique.back().kind |= edges[keyed[i].input].kind;
    uniqueOfKeyed[i] = static_cast<std::uint32_t>(unique.size() - 1);
  }
  const std::size_t ne = unique.size();
  if (ne == 0) return out;

  // 2. Compact the vertices the edges touch; incidence lists (half-edge h = 2e + end).
  std::vector<std::uint32_t> verts;
  verts.reserve(2 * ne);
  for (const Edge& e : unique) {
    verts.push_back(e.a);
    verts.push_back(e.b);
  }
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  auto local = [&](std::uint32_t v) {
    return static_cast<std::uint32_t>(std::lower_bound(verts.begin(), verts.end(), v) - verts.begin());
  };
  std::vector<std::uint32_t> halfVertex(2 * ne);
  std::vector<std::uint32_t> start(verts.size() + 1, 0);
  for (std::size_t e = 0; e < ne; ++e) {
    halfVertex[2 * e] = local(unique[e].a);
    halfVertex[2 * e + 1] = local(unique[e].b);
    ++start[halfVertex[2 * e] + 1];
    ++start[halfVertex[2 * e + 1] + 1];
  }
  for (std::size_t v = 0; v < verts.size(); ++v) start[v + 1] += start[v];
  std::vector<std::uint32_t> incident(2 * ne), fill(start.begin(), start.end() - 1);
  for (std::uint32_t h = 0; h < 2 * ne; ++h) incident[fill[halfVertex[h]]++] = h;

  // 3. Pair half-edges at each vertex where the line continues: straightest pairs first.
  auto pos = [&](std::uint32_t localV) { return vertices[verts[localV]]; };
  const float cosMax = std::cos(glm::radians(opt.maxTurnDeg));
  std::vector<std::uint32_t> partner(2 * ne, kNone);
  struct Pair {
    float cosTurn;
    std::uint32_t h0, h1;
  };
  std::vector<Pair> pairs;
  for (std::size_t v = 0; v < verts.size(); ++v) {
    const std::uint32_t deg = start[v + 1] - start[v];
    if (deg < 2 || (deg > 2 && !opt.chainThroughJunctions)) continue;
    pairs.clear();
    const glm::vec3 p = pos(static_cast<std::uint32_t>(v));
    for (std::uint32_t i = start[v]; i < start[v + 1]; ++i)
      for (std::uint32_t j = i + 1; j < start[v + 1]; ++j) {
        const std::uint32_t hi = incident[i], hj = incident[j];
        if (unique[hi / 2].component != unique[hj / 2].component) continue;
        const glm::vec3 dIn = glm::normalize(p - pos(halfVertex[hi ^ 1u]));
        const glm::vec3 dOut = glm::normalize(pos(halfVertex[hj ^ 1u]) - p);
        const float c = glm::dot(dIn, dOut);
        if (c > cosMax) pairs.push_back({c, hi, hj});
      }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
      return x.cosTurn != y.cosTurn ? x.cosTurn > y.cosTurn : (x.h0 != y.h0 ? x.h0 < y.h0 : x.h1 < y.h1);
    });
    for (const Pair& pr : pairs) {
      if (partner[pr.h0] != kNone || partner[pr.h1] != kNone) continue;
      partner[pr.h0] = pr.h1;
      partner[pr.h1] = pr.h0;
    }
  }

  // 4. Walk: open chains from their unpaired ends first, then the closed loops left over.
  std::vector<std::uint8_t> visited(ne, 0);
  std::vector<std::uint32_t> pathOfUnique(ne, kNone);
  std::vector<glm::vec3> pts;
  auto walk = [&](std::uint32_t h, bool isClosed) {
    pts.clear();
    pts.push_back(pos(halfVertex[h]));
    std::uint8_t kind = 0;
    const std::uint32_t comp = unique[h / 2].component;
    const auto pathIndex = static_cast<std::uint32_t>(out.pathCount());
    while (true) {
      const std::uint32_t e = h / 2;
      visited[e] = 1;
      pathOfUnique[e] = pathIndex;
      kind |= unique[e].kind;
      const std::uint32_t far = h ^ 1u;
      pts.push_back(pos(halfVertex[far]));
      const std::uint32_t next = partner[far];
      if (next == kNone || visited[next / 2]) break;
      h = next;
    }
    out.addPath(pts, kind, comp, isClosed);
  };
  for (std::uint32_t h = 0; h < 2 * ne; ++h)
    if (partner[h] == kNone && !visited[h / 2]) walk(h, false);
  for (std::uint32_t e = 0; e < ne; ++e)
    if (!visited[e]) walk(2 * e, true);

  if (pathOfEdge)
    for (std::size_t i = 0; i < keyed.size(); ++i)
      (*pathOfEdge)[keyed[i].input] = pathOfUnique[uniqueOfKeyed[i]];
  return out;
}

}  // namespace sf::lines
