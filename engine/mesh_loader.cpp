// OBJ/MTL loading through tinyobjloader, with the checks it does not make.
#include "engine/mesh_loader.hpp"

#include <tiny_obj_loader.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "engine/error.hpp"

namespace gspm {

namespace {

// tinyobjloader reads a coordinate it cannot parse ("nan", "inf", "1,5") as 0
// and an overflowing one as inf, silently. Scan the vertex lines ourselves so
// such input is rejected with the vertex number and line.
void checkVertexLines(const std::string& text, const std::string& objPath,
                      const std::string& context) {
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  int vertex = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    const char* p = line.c_str();
    p += std::strspn(p, " \t");
    if (p[0] != 'v' || (p[1] != ' ' && p[1] != '\t')) continue;
    ++vertex;
    p += 1;
    for (int k = 0; k < 3; ++k) {
      p += std::strspn(p, " \t");
      const size_t len = std::strcspn(p, " \t\r");
      const std::string token(p, len);
      auto fail = [&](const std::string& what) {
        throw InputError(
            objPath, "",
            "vertex " + std::to_string(vertex) + " " + what + " (mesh of " + context + ")", lineNo);
      };
      if (token.empty()) fail("has fewer than 3 coordinates");
      char* end = nullptr;
      const double x = std::strtod(token.c_str(), &end);
      if (end != token.c_str() + token.size())
        fail("has a coordinate '" + token + "' that is not a number");
      if (!std::isfinite(x)) fail("has a non-finite coordinate '" + token + "'");
      // strtod also takes hex floats, which tinyobjloader would read as 0.
      if (token.find_first_not_of("0123456789+-.eE") != std::string::npos)
        fail("has a coordinate '" + token + "' in a form OBJ readers do not accept");
      p += len;
    }
  }
}

void checkColor(const tinyobj::real_t c[3], const char* what, bool unitRange,
                const tinyobj::material_t& m, const std::string& objPath) {
  for (int k = 0; k < 3; ++k) {
    const double x = c[k];
    const bool ok = std::isfinite(x) && x >= 0.0 && (!unitRange || x <= 1.0) &&
                    x <= double(std::numeric_limits<float>::max());
    if (!ok)
      throw InputError(objPath, "",
                       "MTL material '" + m.name + "': " + what + " must be " +
                           (unitRange ? "in [0, 1]" : ">= 0 and finite") + ", got " +
                           formatNumber(x));
  }
}

Color toColor(const tinyobj::real_t c[3]) {
  return Color(float(c[0]), float(c[1]), float(c[2]));
}

bool isBlack(const tinyobj::real_t c[3]) {
  return c[0] == 0 && c[1] == 0 && c[2] == 0;
}

Material convertMaterial(const tinyobj::material_t& m, const std::string& objPath) {
  checkColor(m.diffuse, "Kd", true, m, objPath);
  checkColor(m.emission, "Ke", false, m, objPath);
  Material out;
  out.name = m.name;
  out.albedo = toColor(m.diffuse);
  if (!isBlack(m.emission)) {
    out.type = MaterialType::Emissive;
    out.radiance = toColor(m.emission);
  } else if (m.illum == 5) {
    checkColor(m.specular, "Ks", true, m, objPath);
    out.type = MaterialType::Mirror;
    out.albedo = isBlack(m.specular) ? Color(1.0f) : toColor(m.specular);
  } else if (m.illum == 4 || m.illum == 6 || m.illum == 7) {
    checkColor(m.transmittance, "Tf", true, m, objPath);
    out.type = MaterialType::Dielectric;
    out.albedo = isBlack(m.transmittance) ? Color(1.0f) : toColor(m.transmittance);
    // tinyobjloader reports an absent Ni as 1, which would make invisible glass.
    const double ior = double(m.ior) == 1.0 ? 1.5 : double(m.ior);
    if (!(ior >= 1.0 && ior <= 4.0))
      throw InputError(
          objPath, "",
          "MTL material '" + m.name + "': Ni must be in [1, 4], got " + formatNumber(ior));
    out.ior = float(ior);
  }
  return out;
}

// tinyobjloader's MaterialFileReader for one search folder (the OBJ's, as
// ObjReader::ParseFromFile gives it), which also records the files it read:
// whoever caches a render of the scene needs them (verify/reference_cache.hpp).
class RecordingMaterialReader : public tinyobj::MaterialReader {
 public:
  explicit RecordingMaterialReader(std::string folder) : folder_(std::move(folder)) {}

  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* nameToIndex, std::string* warning,
                  std::string* error) override {
    // Joined as tinyobjloader's JoinPath joins them.
    const std::string path =
        folder_.empty() ? name : folder_ + (folder_.back() == '/' ? "" : "/") + name;
    std::ifstream in(path);
    if (!in) {
      // The wording the missing-MTL check in loadObj looks for.
      *warning += "Material file [ " + name + " ] not found in a path : " + folder_ + "\n";
      return false;
    }
    tinyobj::LoadMtl(nameToIndex, materials, &in, warning, error);
    files.push_back(path);
    return true;
  }

  std::vector<std::string> files;

 private:
  std::string folder_;
};

}  // namespace

TriangleMesh loadObj(const std::string& objPath, const MeshReference& ref) {
  std::ifstream file(objPath, std::ios::binary);
  if (!file || std::filesystem::is_directory(objPath))
    throw InputError(ref.sceneFile, ref.jsonPointer, "cannot open mesh file '" + objPath + "'",
                     ref.line);
  std::stringstream buffer;
  buffer << file.rdbuf();
  const std::string context = ref.sceneFile + " " + ref.jsonPointer;
  checkVertexLines(buffer.str(), objPath, context);

  // tinyobjloader's own reader, except that it records the MTL files it reads.
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warning, error;
  RecordingMaterialReader mtlReader(std::filesystem::path(objPath).parent_path().string());
  std::istringstream objText(buffer.str());
  if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warning, &error, &objText, &mtlReader,
                        /*triangulate=*/true, /*default_vcols_fallback=*/false))
    throw InputError(objPath, "", "cannot read OBJ: " + error);
  // A named MTL that cannot be found would leave every face without material.
  const size_t missing = warning.find("Material file [");
  if (missing != std::string::npos)
    throw InputError(objPath, "", warning.substr(missing, warning.find('\n', missing) - missing));

  TriangleMesh mesh;
  mesh.mtlFiles = mtlReader.files;
  const size_t vertexCount = attrib.vertices.size() / 3;
  mesh.vertices.reserve(vertexCount);
  for (size_t i = 0; i < vertexCount; ++i) {
    const glm::dvec3 v(attrib.vertices[3 * i], attrib.vertices[3 * i + 1],
                       attrib.vertices[3 * i + 2]);
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
      throw InputError(objPath, "",
                       "vertex " + std::to_string(i + 1) + " overflows single precision");
    mesh.vertices.push_back(v);
  }
  for (const tinyobj::material_t& m : materials)
    mesh.materials.push_back(convertMaterial(m, objPath));

  for (const tinyobj::shape_t& shape : shapes) {
    const tinyobj::mesh_t& m = shape.mesh;
    size_t offset = 0;
    for (size_t f = 0; f < m.num_face_vertices.size(); ++f) {
      const size_t n = m.num_face_vertices[f];
      if (n != 3)
        throw InputError(objPath, "",
                         "face " + std::to_string(f + 1) + " of '" + shape.name + "' has " +
                             std::to_string(n) + " vertices after triangulation");
      glm::ivec3 face;
      for (size_t k = 0; k < 3; ++k) {
        const int vi = m.indices[offset + k].vertex_index;
        if (vi < 0 || size_t(vi) >= vertexCount)
          throw InputError(objPath, "",
                           "face " + std::to_string(f + 1) + " of '" + shape.name +
                               "' refers to vertex " + std::to_string(vi + 1) +
                               ", but the file has " + std::to_string(vertexCount));
        face[int(k)] = vi;
      }
      offset += 3;
      const int mat = f < m.material_ids.size() ? m.material_ids[f] : -1;
      mesh.faces.push_back(face);
      mesh.faceMaterial.push_back(mat >= 0 && size_t(mat) < mesh.materials.size() ? mat : -1);
    }
  }
  return mesh;
}

}  // namespace gspm
