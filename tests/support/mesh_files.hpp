// Mesh files written by tests and benchmarks: one indexed triangle mesh as
// OBJ, ASCII or binary PLY, and glTF 2.0 (.gltf + .bin, or .glb), so the
// loaders can be checked against each other on the same triangles.
#pragma once

#include <cmath>
#include <cstdio>
#include <fstream>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace gspm::test {

struct IndexedMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // per vertex, or empty
  std::vector<glm::vec2> uvs;      // per vertex (OBJ convention, v up), or empty
  std::vector<glm::uvec3> faces;
};

// A UV sphere of `rings` x `segments` quads (two triangles each, poles
// included), unit radius at the origin, outward winding and normals.
inline IndexedMesh makeSphere(int rings, int segments) {
  IndexedMesh m;
  const double pi = 3.14159265358979323846;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double theta = pi * i / rings, phi = 2.0 * pi * j / segments;
      const glm::vec3 p(std::sin(theta) * std::cos(phi), std::cos(theta),
                        std::sin(theta) * std::sin(phi));
      m.positions.push_back(p);
      m.normals.push_back(p);
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const unsigned a = unsigned(i * segments + j),
                     b = unsigned(i * segments + (j + 1) % segments);
      const unsigned c = a + unsigned(segments), d = b + unsigned(segments);
      m.faces.emplace_back(a, b, c);
      m.faces.emplace_back(b, d, c);
    }
  return m;
}

// Floats printed with 9 significant digits read back as the same float.
inline void writeObj(const std::string& path, const IndexedMesh& m) {
  FILE* f = std::fopen(path.c_str(), "w");
  for (const glm::vec3& p : m.positions)
    std::fprintf(f, "v %.9g %.9g %.9g\n", double(p.x), double(p.y), double(p.z));
  for (const glm::vec3& n : m.normals)
    std::fprintf(f, "vn %.9g %.9g %.9g\n", double(n.x), double(n.y), double(n.z));
  for (const glm::uvec3& t : m.faces) {
    if (m.normals.empty())
      std::fprintf(f, "f %u %u %u\n", t.x + 1, t.y + 1, t.z + 1);
    else
      std::fprintf(f, "f %u//%u %u//%u %u//%u\n", t.x + 1, t.x + 1, t.y + 1, t.y + 1, t.z + 1,
                   t.z + 1);
  }
  std::fclose(f);
}

inline void writePly(const std::string& path, const IndexedMesh& m, bool binary) {
  std::ofstream f(path, std::ios::binary);
  const bool normals = !m.normals.empty();
  f << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\n"
    << "element vertex " << m.positions.size() << "\n"
    << "property float x\nproperty float y\nproperty float z\n"
    << (normals ? "property float nx\nproperty float ny\nproperty float nz\n" : "")
    << "element face " << m.faces.size() << "\n"
    << "property list uchar int vertex_indices\nend_header\n";
  char line[256];
  for (size_t i = 0; i < m.positions.size(); ++i) {
    float v[6] = {m.positions[i].x, m.positions[i].y, m.positions[i].z};
    if (normals) v[3] = m.normals[i].x, v[4] = m.normals[i].y, v[5] = m.normals[i].z;
    const int n = normals ? 6 : 3;
    if (binary) {
      f.write(reinterpret_cast<const char*>(v), std::streamsize(n * sizeof(float)));
    } else {
      int len = 0;
      for (int k = 0; k < n; ++k)
        len += std::snprintf(line + len, sizeof line - size_t(len), k ? " %.9g" : "%.9g",
                             double(v[k]));
      f << line << "\n";
    }
  }
  for (const glm::uvec3& t : m.faces) {
    if (binary) {
      const unsigned char three = 3;
      const int idx[3] = {int(t.x), int(t.y), int(t.z)};
      f.write(reinterpret_cast<const char*>(&three), 1);
      f.write(reinterpret_cast<const char*>(idx), sizeof idx);
    } else {
      f << "3 " << t.x << " " << t.y << " " << t.z << "\n";
    }
  }
}

struct GltfOptions {
  bool binary = false;  // .glb (one file) instead of .gltf + .bin
  // "nodes" and "scenes"; default: one node instancing mesh 0.
  nlohmann::json nodes = nlohmann::json::array({{{"mesh", 0}}});
  nlohmann::json scenes = nlohmann::json::array({{{"nodes", {0}}}});
  // "materials"; the primitive uses material 0 when there is one.
  nlohmann::json materials = nlohmann::json::array(
      {{{"name", "grey"},
        {"pbrMetallicRoughness",
         {{"baseColorFactor", {0.5, 0.5, 0.5, 1.0}}, {"metallicFactor", 0.0}}}}});
  nlohmann::json extra = nlohmann::json::object();  // more top-level keys ("images", "textures")
};

// The glTF JSON (without "buffers" uri for .glb) and its one buffer.
inline void writeGltf(const std::string& path, const IndexedMesh& m, const GltfOptions& o = {}) {
  std::string bin;
  auto append = [&](const void* data, size_t bytes) {
    bin.append(static_cast<const char*>(data), bytes);
  };
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec3& p : m.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  append(m.positions.data(), m.positions.size() * sizeof(glm::vec3));
  const size_t normalsAt = bin.size();
  append(m.normals.data(), m.normals.size() * sizeof(glm::vec3));
  const size_t uvsAt = bin.size();
  for (const glm::vec2& uv : m.uvs) {
    const glm::vec2 flipped(uv.x, 1.0f - uv.y);  // glTF's v runs down the image
    append(&flipped, sizeof flipped);
  }
  const size_t indicesAt = bin.size();
  append(m.faces.data(), m.faces.size() * sizeof(glm::uvec3));
  while (bin.size() % 4) bin.push_back('\0');

  using nlohmann::json;
  json attributes = {{"POSITION", 0}};
  json views = json::array(
      {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", normalsAt}},
       {{"buffer", 0}, {"byteOffset", indicesAt}, {"byteLength", m.faces.size() * 12}}});
  json accessors = json::array({{{"bufferView", 0},
                                 {"componentType", 5126},
                                 {"count", m.positions.size()},
                                 {"type", "VEC3"},
                                 {"min", {lo.x, lo.y, lo.z}},
                                 {"max", {hi.x, hi.y, hi.z}}},
                                {{"bufferView", 1},
                                 {"componentType", 5125},
                                 {"count", m.faces.size() * 3},
                                 {"type", "SCALAR"}}});
  // A float attribute of `count` elements in bin[from, to), with its own view.
  auto addAttribute = [&](const char* name, size_t from, size_t to, size_t count,
                          const char* type) {
    if (count == 0) return;
    views.push_back({{"buffer", 0}, {"byteOffset", from}, {"byteLength", to - from}});
    accessors.push_back({{"bufferView", views.size() - 1},
                         {"componentType", 5126},
                         {"count", count},
                         {"type", type}});
    attributes[name] = accessors.size() - 1;
  };
  addAttribute("NORMAL", normalsAt, uvsAt, m.normals.size(), "VEC3");
  addAttribute("TEXCOORD_0", uvsAt, indicesAt, m.uvs.size(), "VEC2");
  json primitive = {{"attributes", attributes}, {"indices", 1}};
  if (!o.materials.empty()) primitive["material"] = 0;
  json g = {{"asset", {{"version", "2.0"}}},
            {"bufferViews", views},
            {"accessors", accessors},
            {"meshes", json::array({{{"primitives", json::array({primitive})}}})},
            {"nodes", o.nodes},
            {"scenes", o.scenes},
            {"scene", 0}};
  if (!o.materials.empty()) g["materials"] = o.materials;
  for (const auto& [key, value] : o.extra.items()) g[key] = value;
  if (!o.binary) {
    const std::string binName = path.substr(path.find_last_of('/') + 1) + ".bin";
    g["buffers"] = json::array({{{"uri", binName}, {"byteLength", bin.size()}}});
    std::ofstream(path + ".bin", std::ios::binary) << bin;
    std::ofstream(path) << g.dump(1);
    return;
  }
  g["buffers"] = json::array({{{"byteLength", bin.size()}}});
  std::string text = g.dump();
  while (text.size() % 4) text.push_back(' ');
  const uint32_t total = uint32_t(12 + 8 + text.size() + 8 + bin.size());
  const uint32_t header[3] = {0x46546C67u, 2u, total};                 // "glTF", version 2
  const uint32_t jsonChunk[2] = {uint32_t(text.size()), 0x4E4F534Au};  // "JSON"
  const uint32_t binChunk[2] = {uint32_t(bin.size()), 0x004E4942u};    // "BIN\0"
  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char*>(header), sizeof header);
  f.write(reinterpret_cast<const char*>(jsonChunk), sizeof jsonChunk);
  f << text;
  f.write(reinterpret_cast<const char*>(binChunk), sizeof binChunk);
  f << bin;
}

}  // namespace gspm::test
