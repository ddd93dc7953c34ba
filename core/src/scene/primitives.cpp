#include "sf/scene/primitives.h"

#include <algorithm>
#include <cmath>

namespace sf::scene {

namespace {
std::uint32_t addComponent(Scene& s, const std::string& name, const glm::vec3& colour,
                           bool hasColour) {
  Component c;
  c.name = name;
  c.meshName = name;
  c.materialName = name + "_material";
  c.materialColour = colour;
  c.hasMaterialColour = hasColour;
  c.firstIndex = static_cast<std::uint32_t>(s.mesh.indices.size());
  s.components.push_back(c);
  return static_cast<std::uint32_t>(s.components.size() - 1);
}
void closeComponent(Scene& s, std::uint32_t id) {
  auto& c = s.components[id];
  c.indexCount = static_cast<std::uint32_t>(s.mesh.indices.size()) - c.firstIndex;
}
}  // namespace

void addBox(Scene& s, const glm::vec3& lo, const glm::vec3& hi, const std::string& name,
            const glm::vec3& colour) {
  std::uint32_t id = addComponent(s, name, colour, true);
  auto base = static_cast<std::uint32_t>(s.mesh.positions.size());
  for (int i = 0; i < 8; ++i) {
    glm::vec3 p((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
    s.mesh.positions.push_back(p);
    s.mesh.normals.emplace_back(0.f);
    s.mesh.componentOfVertex.push_back(id);
  }
  // Faces wound counter-clockwise seen from outside.
  const std::uint32_t quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) {
    for (std::uint32_t v : {q[0], q[1], q[2], q[0], q[2], q[3]}) s.mesh.indices.push_back(base + v);
  }
  closeComponent(s, id);
}

void addCylinder(Scene& s, const glm::vec3& base, float radius, float height, int segments, const std::string& name,
                 const glm::vec3& colour) {
  std::uint32_t id = addComponent(s, name, colour, true);
  const auto first = static_cast<std::uint32_t>(s.mesh.positions.size());
  const int n = std::max(segments, 3);
  auto push = [&](const glm::vec3& p) {
    s.mesh.positions.push_back(p);
    s.mesh.normals.emplace_back(0.f);
    s.mesh.componentOfVertex.push_back(id);
  };
  for (int ring = 0; ring < 2; ++ring)
    for (int i = 0; i < n; ++i) {
      const float a = 6.2831853f * static_cast<float>(i) / static_cast<float>(n);
      push(base + glm::vec3(radius * std::cos(a), ring ? height : 0.f, radius * std::sin(a)));
    }
  push(base);                                // bottom centre: first + 2n
  push(base + glm::vec3(0.f, height, 0.f));  // top centre
  const auto nn = static_cast<std::uint32_t>(n);
  for (std::uint32_t i = 0; i < nn; ++i) {
    const std::uint32_t j = (i + 1) % nn, b0 = first + i, b1 = first + j, t0 = first + nn + i, t1 = first + nn + j;
    // Counter-clockwise seen from outside (angles run from +X toward +Z).
    for (std::uint32_t v : {b0, t0, t1, b0, t1, b1}) s.mesh.indices.push_back(v);
    for (std::uint32_t v : {first + 2 * nn, b0, b1}) s.mesh.indices.push_back(v);
    for (std::uint32_t v : {first + 2 * nn + 1, t1, t0}) s.mesh.indices.push_back(v);
  }
  closeComponent(s, id);
}

void addGrid(Scene& s, const glm::vec3& lo, const glm::vec3& hi, int cellsX, int cellsZ,
             const std::string& name, bool componentPerCell) {
  if (!componentPerCell) {
    std::uint32_t id = addComponent(s, name, glm::vec3(0.8f), false);
    auto base = static_cast<std::uint32_t>(s.mesh.positions.size());
    for (int j = 0; j <= cellsZ; ++j)
      for (int i = 0; i <= cellsX; ++i) {
        float u = static_cast<float>(i) / static_cast<float>(cellsX);
        float v = static_cast<float>(j) / static_cast<float>(cellsZ);
        s.mesh.positions.emplace_back(lo.x + u * (hi.x - lo.x), lo.y, lo.z + v * (hi.z - lo.z));
        s.mesh.normals.emplace_back(0.f, 1.f, 0.f);
        s.mesh.componentOfVertex.push_back(id);
      }
    auto at = [&](int i, int j) { return base + static_cast<std::uint32_t>(j * (cellsX + 1) + i); };
    for (int j = 0; j < cellsZ; ++j)
      for (int i = 0; i < cellsX; ++i) {
        for (std::uint32_t v : {at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i + 1, j)})
          s.mesh.indices.push_back(v);
      }
    closeComponent(s, id);
    return;
  }
  for (int j = 0; j < cellsZ; ++j)
    for (int i = 0; i < cellsX; ++i) {
      std::uint32_t id = addComponent(s, name + "_" + std::to_string(i) + "_" + std::to_string(j),
                                      glm::vec3(0.8f), false);
      auto base = static_cast<std::uint32_t>(s.mesh.positions.size());
      float x0 = lo.x + (hi.x - lo.x) * static_cast<float>(i) / static_cast<float>(cellsX);
      float x1 = lo.x + (hi.x - lo.x) * static_cast<float>(i + 1) / static_cast<float>(cellsX);
      float z0 = lo.z + (hi.z - lo.z) * static_cast<float>(j) / static_cast<float>(cellsZ);
      float z1 = lo.z + (hi.z - lo.z) * static_cast<float>(j + 1) / static_cast<float>(cellsZ);
      for (glm::vec3 p : {glm::vec3(x0, lo.y, z0), glm::vec3(x0, lo.y, z1), glm::vec3(x1, lo.y, z1),
                          glm::vec3(x1, lo.y, z0)}) {
        s.mesh.positions.push_back(p);
        s.mesh.normals.emplace_back(0.f, 1.f, 0.f);
        s.mesh.componentOfVertex.push_back(id);
      }
      for (std::uint32_t v : {0u, 1u, 2u, 0u, 2u, 3u}) s.mesh.indices.push_back(base + v);
      closeComponent(s, id);
    }
}

void finalizeScene(Scene& s) {
  s.bounds = Bounds{};
  for (const auto& p : s.mesh.positions) s.bounds.extend(p);
  for (const auto& p : s.lines.points) s.bounds.extend(p);
  std::vector<glm::vec3> n(s.mesh.positions.size(), glm::vec3(0.f));
  for (std::size_t t = 0; t + 2 < s.mesh.indices.size(); t += 3) {
    auto a = s.mesh.indices[t], b = s.mesh.indices[t + 1], c = s.mesh.indices[t + 2];
    glm::vec3 fn = glm::cross(s.mesh.positions[b] - s.mesh.positions[a],
                              s.mesh.positions[c] - s.mesh.positions[a]);
    n[a] += fn;
    n[b] += fn;
    n[c] += fn;
  }
  for (auto& v : n) {
    float l = glm::length(v);
    v = l > 0 ? v / l : glm::vec3(0.f, 1.f, 0.f);
  }
  s.mesh.normals = std::move(n);
}

}  // namespace sf::scene
