// OBJ/MTL loading through tinyobjloader, with the checks it does not make.
#include "engine/mesh_loader.hpp"

#include <tiny_obj_loader.h>

#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "engine/error.hpp"
#include "engine/input_file.hpp"
#include "engine/setting_ranges.hpp"

namespace gspm {

namespace {

// What is wrong with one number token of an OBJ or MTL line: "" if
// tinyobjloader reads it as written, else the phrase after "has" that says
// why. tinyobjloader reads a number it cannot parse ("nan", "abc", "1,5") as
// 0 and an overflowing one as inf, silently; strtod also takes hex floats,
// which it would read as 0.
std::string badNumber(const std::string& token, const char* what) {
  if (token.empty()) return std::string("fewer ") + what + "s than it needs";
  char* end = nullptr;
  const double x = std::strtod(token.c_str(), &end);
  if (end != token.c_str() + token.size())
    return std::string("a ") + what + " '" + token + "' that is not a number";
  if (!std::isfinite(x)) return std::string("a non-finite ") + what + " '" + token + "'";
  if (token.find_first_not_of("0123456789+-.eE") != std::string::npos)
    return std::string("a ") + what + " '" + token + "' in a form OBJ readers do not accept";
  return "";
}

// The whitespace-separated tokens after a line's keyword.
std::vector<std::string> tokensAfterKeyword(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> tokens;
  std::string t;
  in >> t;  // the keyword
  while (in >> t) tokens.push_back(t);
  return tokens;
}

// A face's vertex reference "v", "v/t", "v//n" or "v/t/n": each index an
// integer (negative: relative) that fits an int and is not 0;
// tinyobjloader wraps an overflowing index into one that may be in range.
std::string badFaceIndex(const std::string& token) {
  size_t from = 0;
  for (int part = 0; part < 3 && from <= token.size(); ++part) {
    const size_t slash = std::min(token.find('/', from), token.size());
    const std::string index = token.substr(from, slash - from);
    from = slash + 1;
    if (index.empty() && part > 0) continue;  // "v//n", "v/t"
    const size_t digits = index[0] == '-' ? 1 : 0;
    if (index.size() == digits ||
        index.find_first_not_of("0123456789", digits) != std::string::npos)
      return "'" + token + "' is not a vertex reference (v, v/t, v//n or v/t/n)";
    if (index.size() - digits > 10 || std::strtoll(index.c_str(), nullptr, 10) > INT_MAX ||
        std::strtoll(index.c_str(), nullptr, 10) < -INT_MAX)
      return "'" + token + "' has an index beyond " + std::to_string(INT_MAX);
    if (std::strtoll(index.c_str(), nullptr, 10) == 0) return "'" + token + "' has index 0";
  }
  return "";
}

// The vertex and face lines, checked before tinyobjloader reads them, so
// bad input is rejected with its line rather than read as something else.
void checkObjLines(const std::string& text, const std::string& objPath,
                   const std::string& context) {
  std::istringstream in(text);
  std::string line;
  int lineNo = 0, vertex = 0, normal = 0, uv = 0, face = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    const char* p = line.c_str() + std::strspn(line.c_str(), " \t");
    const bool isVertex = p[0] == 'v' && (p[1] == ' ' || p[1] == '\t');
    const bool isNormal = p[0] == 'v' && p[1] == 'n' && (p[2] == ' ' || p[2] == '\t');
    const bool isUv = p[0] == 'v' && p[1] == 't' && (p[2] == ' ' || p[2] == '\t');
    const bool isFace = p[0] == 'f' && (p[1] == ' ' || p[1] == '\t');
    // tinyobjloader's skin weights "vw vid joint weight ...": gspm ignores
    // them, but tinyobjloader casts each joint id to int (undefined beyond int).
    const bool isWeight = p[0] == 'v' && p[1] == 'w' && (p[2] == ' ' || p[2] == '\t');
    if (isWeight) {
      const std::vector<std::string> tokens = tokensAfterKeyword(line);
      for (size_t k = 0; k < tokens.size(); ++k) {
        std::string bad = badNumber(tokens[k], "number");
        const double x = bad.empty() ? std::strtod(tokens[k].c_str(), nullptr) : 0.0;
        const bool id = k == 0 || k % 2 == 1;  // the vertex, then each joint
        if (bad.empty() && id && !(x >= 0.0 && x <= INT_MAX && x == std::floor(x)))
          bad = "an id '" + tokens[k] + "' that is not an integer in 0.." + std::to_string(INT_MAX);
        if (!bad.empty())
          throw InputError(objPath, "",
                           "vertex weight line (vw) has " + bad + " (mesh of " + context + ")",
                           lineNo);
      }
      continue;
    }
    if (!isVertex && !isNormal && !isUv && !isFace) continue;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> tokens = tokensAfterKeyword(line);
    // The first `need` numbers (all of them with `all`) of a v, vn or vt line.
    const auto checkNumbers = [&](const std::string& noun, int index, size_t need, const char* unit,
                                  bool all) {
      for (size_t k = 0; k < (all ? std::max(need, tokens.size()) : need); ++k) {
        const std::string bad = k < tokens.size()
                                    ? badNumber(tokens[k], unit)
                                    : "fewer than " + std::to_string(need) + " " + unit + "s";
        if (!bad.empty())
          throw InputError(
              objPath, "",
              noun + " " + std::to_string(index) + " has " + bad + " (mesh of " + context + ")",
              lineNo);
      }
    };
    if (isUv) {
      checkNumbers("texture coordinate", ++uv, 2, "coordinate", true);
    } else if (isNormal) {
      checkNumbers("normal", ++normal, 3, "component", false);
    } else if (isVertex) {
      checkNumbers("vertex", ++vertex, 3, "coordinate", false);
    } else {
      ++face;
      if (tokens.size() < 3)
        throw InputError(objPath, "",
                         "face " + std::to_string(face) + " has " + std::to_string(tokens.size()) +
                             " vertices, at least 3 needed (mesh of " + context + ")",
                         lineNo);
      for (const std::string& t : tokens)
        if (const std::string bad = badFaceIndex(t); !bad.empty())
          throw InputError(
              objPath, "",
              "face " + std::to_string(face) + ": " + bad + " (mesh of " + context + ")", lineNo);
    }
  }
}

// The numbers of an MTL file's colour and scalar lines, checked the same way.
void checkMtlLines(const std::string& text, const std::string& mtlPath) {
  std::istringstream in(text);
  std::string line, material;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key;
    if (!(words >> key)) continue;
    if (key == "newmtl") {
      words >> material;
      continue;
    }
    const bool colour = key == "Ka" || key == "Kd" || key == "Ks" || key == "Ke" || key == "Tf";
    const bool scalar = key == "Ns" || key == "Ni" || key == "d" || key == "Tr";
    if (!colour && !scalar) continue;
    const std::vector<std::string> tokens = tokensAfterKeyword(line);
    // "Kd r g b", or "Kd r" for grey; a scalar is one number.
    const bool countOk = scalar ? tokens.size() == 1 : (tokens.size() == 1 || tokens.size() == 3);
    if (!countOk || (colour && tokens[0] == "spectral") || (colour && tokens[0] == "xyz"))
      throw InputError(mtlPath, "",
                       "material '" + material + "': " + key + " needs " +
                           (scalar ? "one number" : "one or three numbers") + ", got '" +
                           line.substr(line.find(key) + key.size()) + "'",
                       lineNo);
    for (const std::string& t : tokens)
      if (const std::string bad = badNumber(t, "number"); !bad.empty())
        throw InputError(mtlPath, "", "material '" + material + "': " + key + " has " + bad,
                         lineNo);
  }
}

// Each component in [0, hi]: 1 for reflectances, kRadianceMax for Ke.
void checkColor(const tinyobj::real_t c[3], const char* what, double hi,
                const tinyobj::material_t& m, const std::string& objPath) {
  for (int k = 0; k < 3; ++k) {
    const double x = c[k];
    if (!(x >= 0.0 && x <= hi))
      throw InputError(objPath, "",
                       "MTL material '" + m.name + "': " + what + " must be in [0, " +
                           formatNumber(hi) + "], got " + formatNumber(x));
  }
}

Color toColor(const tinyobj::real_t c[3]) {
  return Color(float(c[0]), float(c[1]), float(c[2]));
}

bool isBlack(const tinyobj::real_t c[3]) {
  return c[0] == 0 && c[1] == 0 && c[2] == 0;
}

Material convertMaterial(const tinyobj::material_t& m, const std::string& objPath) {
  checkColor(m.diffuse, "Kd", 1.0, m, objPath);
  checkColor(m.emission, "Ke", settings::kRadianceMax, m, objPath);
  Material out;
  out.name = m.name;
  out.albedo = toColor(m.diffuse);
  out.textureScale = Color(1.0f);  // map_Kd replaces Kd
  if (!isBlack(m.emission)) {
    out.kind = &materialKind("emissive");
    out.radiance = toColor(m.emission);
  } else if (m.illum == 5) {
    checkColor(m.specular, "Ks", 1.0, m, objPath);
    out.kind = &materialKind("mirror");
    out.albedo = isBlack(m.specular) ? Color(1.0f) : toColor(m.specular);
  } else if (m.illum == 4 || m.illum == 6 || m.illum == 7) {
    checkColor(m.transmittance, "Tf", 1.0, m, objPath);
    out.kind = &materialKind("dielectric");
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
  RecordingMaterialReader(std::string folder, std::string objPath)
      : folder_(std::move(folder)), objPath_(std::move(objPath)) {}

  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* nameToIndex, std::string* warning,
                  std::string* error) override {
    // Joined as tinyobjloader's JoinPath joins them.
    const std::string path =
        folder_.empty() ? name : folder_ + (folder_.back() == '/' ? "" : "/") + name;
    std::string mtl;
    const InputRead read = readInputFile(path, kMaxMaterialFileBytes, mtl);
    if (read == InputRead::CannotOpen) {
      // The wording the missing-MTL check in loadObj looks for.
      *warning += "Material file [ " + name + " ] not found in a path : " + folder_ + "\n";
      return false;
    }
    if (read != InputRead::Ok)
      throw InputError(objPath_, "",
                       "mtllib '" + name + "' (" + path + ") " +
                           describeInputRead(read, kMaxMaterialFileBytes, "an MTL file"));
    checkMtlLines(mtl, path);
    std::istringstream text(mtl);
    tinyobj::LoadMtl(nameToIndex, materials, &text, warning, error);
    files.push_back(path);
    return true;
  }

  std::vector<std::string> files;

 private:
  std::string folder_, objPath_;
};

}  // namespace

TriangleMesh loadObj(const std::string& objPath, const MeshReference& ref) {
  std::string obj;
  const InputRead read = readInputFile(objPath, kMaxMeshFileBytes, obj);
  if (read == InputRead::CannotOpen)
    throw InputError(ref.sceneFile, ref.jsonPointer, "cannot open mesh file '" + objPath + "'",
                     ref.line);
  if (read != InputRead::Ok)
    throw InputError(
        ref.sceneFile, ref.jsonPointer,
        "mesh file '" + objPath + "' " + describeInputRead(read, kMaxMeshFileBytes, "an OBJ file"),
        ref.line);
  const std::string context = ref.sceneFile + " " + ref.jsonPointer;
  checkObjLines(obj, objPath, context);

  // tinyobjloader's own reader, except that it records the MTL files it reads.
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warning, error;
  RecordingMaterialReader mtlReader(std::filesystem::path(objPath).parent_path().string(), objPath);
  std::istringstream objText(obj);
  if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warning, &error, &objText, &mtlReader,
                        /*triangulate=*/true, /*default_vcols_fallback=*/false))
    throw InputError(objPath, "", "cannot read OBJ: " + error);
  // A named MTL that cannot be found would leave every face without material.
  const size_t missing = warning.find("Material file [");
  if (missing != std::string::npos)
    throw InputError(objPath, "", warning.substr(missing, warning.find('\n', missing) - missing));

  TriangleMesh mesh;
  mesh.extraFiles = mtlReader.files;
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
  const std::filesystem::path folder = std::filesystem::path(objPath).parent_path();
  for (const tinyobj::material_t& m : materials) {
    mesh.materials.push_back(convertMaterial(m, objPath));
    mesh.materialTextures.push_back(
        m.diffuse_texname.empty() ? "" : (folder / m.diffuse_texname).lexically_normal().string());
    if (!m.diffuse_texname.empty() && mesh.materials.back().isSpecular())
      mesh.warnings.push_back("material '" + m.name + "': map_Kd ignored on a mirror or glass");
  }
  const size_t uvCount = attrib.texcoords.size() / 2;
  for (size_t i = 0; i < uvCount; ++i)
    mesh.uvs.emplace_back(attrib.texcoords[2 * i], attrib.texcoords[2 * i + 1]);
  // A zero normal (or one too small to normalise) means none: the face normal.
  const size_t normalCount = attrib.normals.size() / 3;
  std::vector<bool> usableNormal(normalCount);
  for (size_t i = 0; i < normalCount; ++i) {
    const glm::dvec3 n(attrib.normals[3 * i], attrib.normals[3 * i + 1], attrib.normals[3 * i + 2]);
    const double length = glm::length(n);
    usableNormal[i] = length > 1e-20 && std::isfinite(length);
    mesh.normals.push_back(usableNormal[i] ? glm::vec3(n / length) : glm::vec3(0.0f));
  }

  for (const tinyobj::shape_t& shape : shapes) {
    const tinyobj::mesh_t& m = shape.mesh;
    size_t offset = 0;
    for (size_t f = 0; f < m.num_face_vertices.size(); ++f) {
      const size_t n = m.num_face_vertices[f];
      if (n != 3)
        throw InputError(objPath, "",
                         "face " + std::to_string(f + 1) + " of '" + shape.name + "' has " +
                             std::to_string(n) + " vertices after triangulation");
      // An index into the file's vertices, normals or texture coordinates.
      auto checkIndex = [&](int index, size_t count, const char* what) {
        if (index < 0 || size_t(index) >= count)
          throw InputError(objPath, "",
                           "face " + std::to_string(f + 1) + " of '" + shape.name + "' refers to " +
                               what + " " + std::to_string(index + 1) + ", but the file has " +
                               std::to_string(count));
      };
      glm::ivec3 face, faceNormal(-1), faceUv(-1);
      for (size_t k = 0; k < 3; ++k) {
        const int ti = m.indices[offset + k].texcoord_index;
        if (ti >= 0) checkIndex(ti, uvCount, "texture coordinate");
        faceUv[int(k)] = ti;
        const int ni = m.indices[offset + k].normal_index;
        if (ni >= 0) checkIndex(ni, normalCount, "normal");
        if (ni >= 0 && usableNormal[size_t(ni)]) faceNormal[int(k)] = ni;
        const int vi = m.indices[offset + k].vertex_index;
        checkIndex(vi, vertexCount, "vertex");
        face[int(k)] = vi;
      }
      offset += 3;
      const int mat = f < m.material_ids.size() ? m.material_ids[f] : -1;
      mesh.faces.push_back(face);
      mesh.faceNormals.push_back(faceNormal);
      mesh.faceUvs.push_back(faceUv);
      mesh.faceMaterial.push_back(mat >= 0 && size_t(mat) < mesh.materials.size() ? mat : -1);
    }
  }
  // A file without faces (empty, not an OBJ, every face line misspelt) is
  // a mistake, not an empty shape.
  if (mesh.faces.empty()) throw InputError(objPath, "", "has no faces (mesh of " + context + ")");
  if (normalCount == 0) mesh.faceNormals.clear();
  if (uvCount == 0) mesh.faceUvs.clear();
  return mesh;
}

}  // namespace gspm
