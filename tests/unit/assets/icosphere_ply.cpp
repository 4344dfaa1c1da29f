#include "icosphere_ply.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>

namespace fovea::testing {

PlyMesh icosphere(int levels) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  PlyMesh mesh;
  mesh.vertices = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                   {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (auto& v : mesh.vertices) v = glm::normalize(v);
  mesh.faces = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<std::int64_t, std::int64_t>, std::int64_t> midpoints;
    auto midpoint = [&](std::int64_t a, std::int64_t b) {
      auto key = std::minmax(a, b);
      auto [it, inserted] = midpoints.try_emplace({key.first, key.second}, 0);
      if (inserted) {
        mesh.vertices.push_back(glm::normalize(mesh.vertices[a] + mesh.vertices[b]));
        it->second = static_cast<std::int64_t>(mesh.vertices.size() - 1);
      }
      return it->second;
    };
    std::vector<std::vector<std::int64_t>> split;
    for (const auto& f : mesh.faces) {
      const auto ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      split.push_back({f[0], ab, ca});
      split.push_back({f[1], bc, ab});
      split.push_back({f[2], ca, bc});
      split.push_back({ab, bc, ca});
    }
    mesh.faces = std::move(split);
  }
  return mesh;
}

PlyMesh plantFaults(PlyMesh mesh) {
  const auto f0 = mesh.faces[0], f1 = mesh.faces[1], f2 = mesh.faces[2];
  mesh.faces.push_back(f0);                     // duplicate
  mesh.faces.push_back({f1[2], f1[1], f1[0]});  // duplicate, reversed
  mesh.faces.push_back({f2[0], f2[0], f2[1]});  // repeated vertex
  mesh.faces.push_back({f2[1], f2[2], f2[2]});  // repeated vertex
  // Three distinct but collinear points: the new one halfway along an edge.
  mesh.vertices.push_back((mesh.vertices[f0[0]] + mesh.vertices[f0[1]]) / 2.0);
  mesh.faces.push_back({f0[0], f0[1], static_cast<std::int64_t>(mesh.vertices.size() - 1)});
  // A fin: a third face on the edge f2[0] -> f2[1], in the direction f2 uses.
  mesh.vertices.push_back(mesh.vertices[f2[0]] * 1.2);
  mesh.faces.push_back({f2[0], f2[1], static_cast<std::int64_t>(mesh.vertices.size() - 1)});
  mesh.vertices.push_back({5.0, 5.0, 5.0});  // used by no face
  return mesh;
}

namespace {
std::string header(const PlyMesh& mesh, const char* format, const char* coordinate) {
  std::ostringstream out;
  out << "ply\nformat " << format << " 1.0\ncomment fovea bake test\nelement vertex "
      << mesh.vertices.size() << "\nproperty " << coordinate << " x\nproperty " << coordinate
      << " y\nproperty " << coordinate << " z\nelement face " << mesh.faces.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  return out.str();
}
}  // namespace

std::string asciiPly(const PlyMesh& mesh) {
  std::ostringstream out;
  out.precision(17);
  out << header(mesh, "ascii", "float");
  for (const auto& v : mesh.vertices) out << v.x << ' ' << v.y << ' ' << v.z << '\n';
  for (const auto& f : mesh.faces) {
    out << f.size();
    for (auto i : f) out << ' ' << i;
    out << '\n';
  }
  return out.str();
}

std::string binaryPly(const PlyMesh& mesh) {
  std::string out = header(mesh, "binary_little_endian", "float");
  auto append = [&](const void* data, std::size_t size) {
    out.append(static_cast<const char*>(data), size);
  };
  for (const auto& v : mesh.vertices) {
    const float xyz[3] = {static_cast<float>(v.x), static_cast<float>(v.y),
                          static_cast<float>(v.z)};
    append(xyz, sizeof(xyz));
  }
  for (const auto& f : mesh.faces) {
    const auto count = static_cast<unsigned char>(f.size());
    append(&count, 1);
    for (auto i : f) {
      const auto index = static_cast<std::int32_t>(i);
      append(&index, 4);
    }
  }
  return out;
}

}  // namespace fovea::testing
