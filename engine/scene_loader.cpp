// Scene file reading: JSON through the checked reader, meshes through the
// mesh-file loaders, transforms applied in double precision, then
// Scene::finalize().
#include "engine/scene_loader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "engine/error.hpp"
#include "engine/input_file.hpp"
#include "engine/json_reader.hpp"
#include "engine/mesh_file.hpp"
#include "engine/setting_ranges.hpp"

namespace gspm {

namespace {

constexpr double kFloatMax = double(std::numeric_limits<float>::max());

// Scale, then rotate about +y, then translate; in double so a scene moved to
// 1e6 or shrunk to 1e-4 loses nothing before the final rounding to float.
struct Transform {
  glm::dvec3 scale{1.0};
  double cosY = 1.0, sinY = 0.0;
  glm::dvec3 translate{0.0};

  glm::dvec3 linear(const glm::dvec3& v) const {
    const glm::dvec3 s = v * scale;
    return {cosY * s.x + sinY * s.z, s.y, -sinY * s.x + cosY * s.z};
  }
  glm::dvec3 point(const glm::dvec3& p) const { return linear(p) + translate; }
  // Normals go through the inverse transpose: the rotation of n / scale.
  glm::dvec3 normal(const glm::dvec3& n) const {
    const glm::dvec3 s = n / scale;
    return {cosY * s.x + sinY * s.z, s.y, -sinY * s.x + cosY * s.z};
  }
  bool mirrors() const { return scale.x * scale.y * scale.z < 0.0; }
};

Transform readTransform(const JsonValue& value) {
  JsonObject o = value.asObject();
  Transform t;
  if (auto s = o.find("scale")) {
    t.scale = s->raw().is_array() ? s->asVec3() : glm::dvec3(s->asNumber());
    if (t.scale.x == 0.0 || t.scale.y == 0.0 || t.scale.z == 0.0)
      s->fail("scale must be non-zero (it would flatten every shape)");
  }
  const double degrees = o.number("rotate_y", 0.0);
  // Quarter turns exactly, so axis-aligned walls stay axis-aligned.
  const double quarters = degrees / 90.0;
  if (quarters == std::floor(quarters) && std::fabs(quarters) < 1e9) {
    const int q = ((int(std::fmod(quarters, 4.0)) % 4) + 4) % 4;
    const double c[4] = {1, 0, -1, 0}, s[4] = {0, 1, 0, -1};
    t.cosY = c[q];
    t.sinY = s[q];
  } else {
    const double r = degrees * (3.14159265358979323846 / 180.0);
    t.cosY = std::cos(r);
    t.sinY = std::sin(r);
  }
  t.translate = o.vec3("translate", glm::dvec3(0.0));
  o.finish();
  return t;
}

// Texture coordinates end up in float, where a finite double beyond about
// 3.4e38 would become infinite.
double fitFloat(const JsonValue& v, double x) {
  if (std::fabs(x) > kFloatMax) v.fail(v.name() + " overflows single precision");
  return x;
}
// World coordinates stay within float's range (the renderer's local frame
// could hold more, but a scene file beyond it is almost surely a mistake).
bool fitsFloat(const glm::dvec3& p) {
  return std::fabs(p.x) <= kFloatMax && std::fabs(p.y) <= kFloatMax && std::fabs(p.z) <= kFloatMax;
}

std::string joinNames(const std::map<std::string, uint32_t>& names) {
  std::string s;
  for (const auto& [name, unused] : names) {
    (void)unused;
    s += (s.empty() ? "" : ", ") + name;
  }
  return s;
}

class SceneReader {
 public:
  SceneReader(const JsonDocument& doc, std::string baseDir, const SettingDescriptions& settings,
              const SceneChecks& checks)
      : doc_(doc), baseDir_(std::move(baseDir)), settings_(settings), checks_(checks) {}

  Scene read() {
    JsonObject root(JsonValue(doc_, doc_.root(), "", "scene"));
    if (auto t = root.find("transform")) sceneTransform_ = readTransform(*t);
    if (!root.has("camera")) doc_.fail("/camera", "missing camera");
    readCamera(root.get("camera"));
    if (auto r = root.find("render")) readRender(*r);
    if (auto m = root.find("materials")) readMaterials(*m);
    if (auto shapes = root.find("shapes")) {
      const std::vector<JsonValue> list = shapes->asArray();
      for (size_t i = 0; i < list.size(); ++i) readShape(list[i], i);
    }
    root.finish();
    scene_.sourcePath = doc_.fileName();
    scene_.finalize();
    return std::move(scene_);
  }

 private:
  void readCamera(const JsonValue& value) {
    JsonObject o = value.asObject();
    CameraDesc cam;
    const glm::dvec3 position = sceneTransform_.point(o.vec3("position"));
    const glm::dvec3 lookAt = sceneTransform_.point(o.vec3("look_at"));
    const glm::dvec3 up = sceneTransform_.linear(o.vec3("up", glm::dvec3(0, 1, 0)));
    cam.fovYDegrees = float(o.number("fov", double(cam.fovYDegrees), Range::open(0.0, 180.0)));
    if (auto res = o.find("resolution")) {
      const std::vector<JsonValue> wh = res->asArray(2, 2);
      cam.width = int(wh[0].asInt(settings::kResolution.lo, settings::kResolution.hi));
      cam.height = int(wh[1].asInt(settings::kResolution.lo, settings::kResolution.hi));
    }
    o.finish();

    const glm::dvec3 dir = lookAt - position;
    if (!(glm::length(dir) > 0.0)) o.get("look_at").fail("look_at must differ from position");
    if (!(glm::length(up) > 0.0) ||
        glm::length(glm::cross(glm::normalize(dir), glm::normalize(up))) < 1e-9)
      doc_.fail(o.pointer() + "/up", "up must not be zero or parallel to the viewing direction");
    cam.position = position;
    cam.lookAt = lookAt;
    cam.up = Vec3(glm::normalize(up));
    if (!fitsFloat(position) || !fitsFloat(lookAt))
      o.fail("camera position/look_at overflow float after the scene transform");
    scene_.camera = cam;
  }

  // Every key through its description (each part's, given by the caller),
  // whose ranges the command line shares.
  void readRender(const JsonValue& value) {
    JsonObject o = value.asObject();
    for (const SettingDescription& d : settings_) d.readJson(o, scene_.settings);
    if (checks_.samples)
      if (auto samples = o.find("samples")) {
        try {
          checks_.samples(samples->asString());
        } catch (const InputError& e) {
          samples->fail(e.what());  // "sample set \"geodesic:150\": 150 is not ..."
        }
      }
    o.finish();
  }

  void readMaterials(const JsonValue& value) {
    JsonObject table = value.asObject();
    for (auto& [name, entry] : table.members()) addMaterial(readMaterial(name, entry));
  }

  // The kind from the name table (material_table.cpp), its keys read by the kind itself.
  Material readMaterial(const std::string& name, const JsonValue& value) {
    JsonObject o = value.asObject();
    Material m;
    m.name = name;
    std::vector<std::string_view> names;
    for (const MaterialKind* kind : materialKinds()) names.push_back(kind->name);
    m.kind = &materialKind(o.get("type").asEnum(names));
    MaterialJsonContext context;
    context.setTexture = [this](Material& textured, const JsonValue& texture) {
      setTexture(textured, texture);
    };
    m.kind->readJson(o, m, context);
    o.finish();
    return m;
  }

  // A path in the scene file, relative to its folder unless absolute.
  std::string resolve(const JsonValue& value) const {
    std::filesystem::path path(value.asString());
    if (path.is_relative()) path = (std::filesystem::path(baseDir_) / path).lexically_normal();
    return path.string();
  }

  // Makes `m` textured with the image at `path` (read once per scene), its
  // current albedo the texture's scale; the albedo becomes the scaled mean.
  // `where` says who asked for it in messages: the material's "texture" key,
  // or the mesh shape whose file names it.
  void setTexture(Material& m, const std::string& path, const JsonValue& where) {
    auto it = textureIndex_.find(path);
    if (it == textureIndex_.end()) {
      try {
        scene_.textures.push_back(Texture::load(path));
      } catch (const InputError& e) {
        where.fail(e.what());
      }
      scene_.meshFiles.push_back(path);  // what the scene's content comes from
      it = textureIndex_.emplace(path, int(scene_.textures.size()) - 1).first;
    }
    m.texture = it->second;
    m.textureScale = m.albedo;
    m.albedo = m.textureScale * scene_.textures[size_t(m.texture)].mean();
  }

  void setTexture(Material& m, const JsonValue& texture) {
    setTexture(m, resolve(texture), texture);
  }

  // Returns the index of the material, adding it unless one of that name exists.
  uint32_t addMaterial(const Material& m) {
    const auto it = materialIndex_.find(m.name);
    if (it != materialIndex_.end()) return it->second;
    const uint32_t index = uint32_t(scene_.materials.size());
    scene_.materials.push_back(m);
    materialIndex_.emplace(m.name, index);
    return index;
  }

  uint32_t materialReference(const JsonValue& ref) {
    const std::string name = ref.asString();
    const auto it = materialIndex_.find(name);
    if (it != materialIndex_.end()) return it->second;
    std::set<std::string> names;
    for (const auto& [n, unused] : materialIndex_) {
      (void)unused;
      names.insert(n);
    }
    const std::string suggestion = closestMatch(name, names);
    ref.fail("unknown material '" + name + "'" +
             (!suggestion.empty() ? " (did you mean '" + suggestion + "'?)"
              : names.empty()     ? " (the scene defines no materials)"
                                  : " (defined: " + joinNames(materialIndex_) + ")"));
  }

  void readShape(const JsonValue& value, size_t index) {
    JsonObject o = value.asObject();
    const std::string type = o.enumeration("type", {"quad", "triangle", "box", "mesh", "obj"});
    const uint32_t shape = uint32_t(scene_.shapeNames.size());
    scene_.shapeNames.push_back(o.string("name", type + std::to_string(index)));
    Transform local;
    if (auto t = o.find("transform")) local = readTransform(*t);
    Placement place{local, o.pointer()};

    if (type == "quad" || type == "triangle") {
      const uint32_t material = materialReference(o.get("material"));
      const size_t n = type == "quad" ? 4 : 3;
      const std::vector<JsonValue> list = o.get("vertices").asArray(n, n);
      std::vector<glm::dvec3> p;
      for (const JsonValue& v : list) p.push_back(v.asVec3());
      // Texture coordinates: a quad's corners default to (0,0), (1,0), (1,1), (0,1).
      std::vector<Vec2> uv = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      const bool hasUv = n == 4 || o.has("uvs");
      if (auto uvs = o.find("uvs")) {
        const std::vector<JsonValue> pairs = uvs->asArray(n, n);
        for (size_t k = 0; k < n; ++k) {
          const std::vector<JsonValue> c = pairs[k].asArray(2, 2);
          uv[k] =
              Vec2(float(fitFloat(c[0], c[0].asNumber())), float(fitFloat(c[1], c[1].asNumber())));
        }
      }
      Scene::Corners first, second;
      if (hasUv) {
        first.uvs = std::array<Vec2, 3>{uv[0], uv[1], uv[2]};
        second.uvs = std::array<Vec2, 3>{uv[0], uv[2], uv[3]};
      }
      addTriangle(place, p[0], p[1], p[2], material, shape, first);
      if (n == 4) addTriangle(place, p[0], p[2], p[3], material, shape, second);
    } else if (type == "box") {
      const uint32_t material = materialReference(o.get("material"));
      const glm::dvec3 lo = o.vec3("min"), hi = o.vec3("max");
      for (int k = 0; k < 3; ++k)
        if (lo[k] > hi[k]) o.get("max").fail("max must be >= min in every component");
      const bool inward = o.enumeration("normals", "out", {"out", "in"}) == "in";
      addBox(place, lo, hi, inward, material, shape);
    } else {
      addMesh(o, place, shape);
    }
    o.finish();
  }

  struct Placement {
    Transform local;
    std::string pointer;  // of the shape, for overflow errors
  };

  // Transforms and adds one triangle, keeping its winding's orientation
  // relative to the surface when a transform mirrors.
  // The corners' shading normals turn with the surface; a mirror reverses
  // the corners' order, theirs with them.
  void addTriangle(const Placement& place, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c,
                   uint32_t material, uint32_t shape, Scene::Corners corners = {}) {
    const glm::dvec3 pa = sceneTransform_.point(place.local.point(a));
    const glm::dvec3 pb = sceneTransform_.point(place.local.point(b));
    const glm::dvec3 pc = sceneTransform_.point(place.local.point(c));
    if (!fitsFloat(pa) || !fitsFloat(pb) || !fitsFloat(pc))
      doc_.fail(place.pointer, "vertex coordinates overflow float after the transform");
    const bool keep = place.local.mirrors() == sceneTransform_.mirrors();
    if (corners.normals)
      for (int k = 0; k < 3; ++k)
        (*corners.normals)[k] = Vec3(glm::normalize(
            sceneTransform_.normal(place.local.normal(glm::dvec3((*corners.normals)[k])))));
    if (keep) {
      scene_.addTriangle(pa, pb, pc, corners, material, shape);
      return;
    }
    if (corners.normals) std::swap((*corners.normals)[1], (*corners.normals)[2]);
    if (corners.uvs) std::swap((*corners.uvs)[1], (*corners.uvs)[2]);
    scene_.addTriangle(pa, pc, pb, corners, material, shape);
  }

  // Axis-aligned box as 12 triangles. For the face normal to +axis a the
  // edges e_(a+1) and e_(a+2) are taken in cyclic order (their cross product
  // is e_a); the -a face and inward normals reverse that order.
  void addBox(const Placement& place, const glm::dvec3& lo, const glm::dvec3& hi, bool inward,
              uint32_t material, uint32_t shape) {
    for (int a = 0; a < 3; ++a) {
      const int u = (a + 1) % 3, v = (a + 2) % 3;
      for (int side = 0; side < 2; ++side) {
        glm::dvec3 p0 = lo;
        p0[a] = side ? hi[a] : lo[a];
        glm::dvec3 pu = p0, pv = p0, puv = p0;
        pu[u] = hi[u];
        pv[v] = hi[v];
        puv[u] = hi[u];
        puv[v] = hi[v];
        const bool positive = (side == 1) != inward;
        if (positive) {
          addTriangle(place, p0, pu, puv, material, shape);
          addTriangle(place, p0, puv, pv, material, shape);
        } else {
          addTriangle(place, p0, pv, puv, material, shape);
          addTriangle(place, p0, puv, pu, material, shape);
        }
      }
    }
  }

  // A mesh file of any format mesh_file.hpp reads ("obj" is the older name
  // of the same shape).
  void addMesh(JsonObject& o, const Placement& place, uint32_t shape) {
    const JsonValue fileValue = o.get("file");
    const std::string file = fileValue.asString();
    std::filesystem::path path(file);
    if (path.is_relative()) path = (std::filesystem::path(baseDir_) / path).lexically_normal();
    const TriangleMesh mesh =
        loadMeshFile(path.string(), {doc_.fileName(), fileValue.pointer(), fileValue.line()});
    scene_.meshFiles.push_back(path.string());
    scene_.meshFiles.insert(scene_.meshFiles.end(), mesh.extraFiles.begin(), mesh.extraFiles.end());
    for (const std::string& w : mesh.warnings)
      scene_.loadWarnings.push_back(path.string() + ": " + w);

    std::optional<uint32_t> override;
    if (auto m = o.find("material")) override = materialReference(*m);
    std::vector<uint32_t> fromMtl;
    if (!override) {
      for (size_t i = 0; i < mesh.materials.size(); ++i) {
        Material m = mesh.materials[i];
        m.name = file + ":" + m.name;
        if (!mesh.materialTextures[i].empty() && m.isDiffuse()) {
          m.albedo = m.textureScale;
          setTexture(m, mesh.materialTextures[i], fileValue);
        }
        fromMtl.push_back(addMaterial(m));
      }
    }
    bool texturedWithoutUv = false;
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
      uint32_t material;
      if (override) {
        material = *override;
      } else if (mesh.faceMaterial[f] >= 0) {
        material = fromMtl[size_t(mesh.faceMaterial[f])];
      } else {
        fileValue.fail("face " + std::to_string(f + 1) + " of '" + file +
                       "' has no material in the file; give the shape a \"material\"");
      }
      const glm::ivec3 face = mesh.faceNormals.empty() ? glm::ivec3(-1) : mesh.faceNormals[f];
      const glm::ivec3 uv = mesh.faceUvs.empty() ? glm::ivec3(-1) : mesh.faceUvs[f];
      Scene::Corners corners;
      if (face.x >= 0 && face.y >= 0 && face.z >= 0)
        corners.normals = glm::mat3(mesh.normals[size_t(face.x)], mesh.normals[size_t(face.y)],
                                    mesh.normals[size_t(face.z)]);
      if (uv.x >= 0 && uv.y >= 0 && uv.z >= 0)
        corners.uvs = std::array<Vec2, 3>{mesh.uvs[size_t(uv.x)], mesh.uvs[size_t(uv.y)],
                                          mesh.uvs[size_t(uv.z)]};
      else if (scene_.materials[material].texture >= 0)
        texturedWithoutUv = true;
      const glm::ivec3 v = mesh.faces[f];
      addTriangle(place, mesh.vertices[size_t(v.x)], mesh.vertices[size_t(v.y)],
                  mesh.vertices[size_t(v.z)], material, shape, corners);
    }
    if (texturedWithoutUv)
      scene_.loadWarnings.push_back(path.string() +
                                    ": faces of a textured material have no texture coordinates; "
                                    "they take the texture's mean");
  }

  const JsonDocument& doc_;
  std::string baseDir_;
  const SettingDescriptions& settings_;
  const SceneChecks& checks_;
  Scene scene_;
  Transform sceneTransform_;
  std::map<std::string, uint32_t> materialIndex_;
  std::map<std::string, int> textureIndex_;  // path -> Scene::textures index
};

}  // namespace

Scene parseScene(const std::string& jsonText, const std::string& fileName,
                 const std::string& baseDir, const SettingDescriptions& settings,
                 const SceneChecks& checks) {
  const JsonDocument doc(jsonText, fileName);
  return SceneReader(doc, baseDir, settings, checks).read();
}

std::string readSceneFile(const std::string& path) {
  std::string text;
  const InputRead read = readInputFile(path, kMaxSceneFileBytes, text);
  if (read == InputRead::CannotOpen) throw InputError(path, "", "cannot open scene file");
  if (read != InputRead::Ok)
    throw InputError(path, "", describeInputRead(read, kMaxSceneFileBytes, "a scene file"));
  return text;
}

Scene loadScene(const std::string& path, const SettingDescriptions& settings,
                const SceneChecks& checks) {
  const std::string text = readSceneFile(path);
  std::string baseDir = std::filesystem::path(path).parent_path().string();
  if (baseDir.empty()) baseDir = ".";
  return parseScene(text, path, baseDir, settings, checks);
}

}  // namespace gspm
