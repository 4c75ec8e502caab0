// The Assimp side of the PLY and glTF loaders: import, the node walk, checks.
#include "engine/assimp_mesh.hpp"

#include <assimp/DefaultIOSystem.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "engine/error.hpp"

namespace gspm {

namespace {

// Assimp's own file access, recording what it opened besides the mesh file
// (a glTF's .bin): whoever caches a render of the scene needs them.
class RecordingIOSystem : public Assimp::DefaultIOSystem {
 public:
  explicit RecordingIOSystem(std::vector<std::string>& opened) : opened_(opened) {}
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    Assimp::IOStream* stream = DefaultIOSystem::Open(file, mode);
    if (stream) opened_.push_back(file);
    return stream;
  }

 private:
  std::vector<std::string>& opened_;
};

glm::dmat4 toGlm(const aiMatrix4x4& m) {
  // Assimp's matrices are row-major, glm's column-major.
  return glm::dmat4(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4,
                    m.b4, m.c4, m.d4);
}

bool finite(const aiVector3D& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

class Flattener {
 public:
  Flattener(const aiScene& scene, const std::string& path, const char* format,
            const AssimpMaterialConverter& convert, TriangleMesh& mesh)
      : scene_(scene), path_(path), format_(format), convert_(convert), mesh_(mesh) {}

  void node(const aiNode& n, const glm::dmat4& parent) {
    const glm::dmat4 toWorld = parent * toGlm(n.mTransformation);
    for (unsigned i = 0; i < n.mNumMeshes; ++i) instance(*scene_.mMeshes[n.mMeshes[i]], toWorld);
    for (unsigned i = 0; i < n.mNumChildren; ++i) node(*n.mChildren[i], toWorld);
  }

  size_t skippedPrimitives = 0;  // points and lines

 private:
  void instance(const aiMesh& m, const glm::dmat4& toWorld) {
    const size_t base = mesh_.vertices.size();
    for (unsigned v = 0; v < m.mNumVertices; ++v) {
      if (!finite(m.mVertices[v])) notFinite(m, "vertex", v);
      const glm::dvec4 p =
          toWorld * glm::dvec4(m.mVertices[v].x, m.mVertices[v].y, m.mVertices[v].z, 1.0);
      mesh_.vertices.emplace_back(p);
    }
    const glm::dmat3 linear(toWorld);
    const bool mirrors = glm::determinant(linear) < 0.0;
    const size_t normalBase = mesh_.normals.size();
    if (m.HasNormals()) {
      const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(linear));
      for (unsigned v = 0; v < m.mNumVertices; ++v) {
        if (!finite(m.mNormals[v])) notFinite(m, "normal", v);
        const glm::dvec3 n =
            normalMatrix * glm::dvec3(m.mNormals[v].x, m.mNormals[v].y, m.mNormals[v].z);
        const double length = glm::length(n);
        // A zero normal means none: the face normal.
        mesh_.normals.push_back(length > 1e-20 && std::isfinite(length) ? glm::vec3(n / length)
                                                                        : glm::vec3(0.0f));
      }
    }
    const size_t uvBase = mesh_.uvs.size();
    if (m.HasTextureCoords(0))
      for (unsigned v = 0; v < m.mNumVertices; ++v) {
        const aiVector3D& t = m.mTextureCoords[0][v];
        if (!std::isfinite(t.x) || !std::isfinite(t.y)) notFinite(m, "texture coordinate", v);
        mesh_.uvs.emplace_back(t.x, t.y);
      }
    const int material = materialOf(m.mMaterialIndex);
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      if (face.mNumIndices != 3) {
        ++skippedPrimitives;
        continue;
      }
      glm::ivec3 corners(int(face.mIndices[0]), int(face.mIndices[1]), int(face.mIndices[2]));
      if (mirrors) std::swap(corners[1], corners[2]);
      mesh_.faces.push_back(corners + glm::ivec3(int(base)));
      mesh_.faceMaterial.push_back(material);
      glm::ivec3 normals(-1);
      for (int k = 0; m.HasNormals() && k < 3; ++k) {
        const size_t at = normalBase + size_t(corners[k]);
        if (mesh_.normals[at] != glm::vec3(0.0f)) normals[k] = int(at);
      }
      mesh_.faceNormals.push_back(normals);
      mesh_.faceUvs.push_back(m.HasTextureCoords(0) ? corners + glm::ivec3(int(uvBase))
                                                    : glm::ivec3(-1));
    }
  }

  [[noreturn]] void notFinite(const aiMesh& m, const char* what, unsigned index) const {
    std::ostringstream s;  // (string + chains trip a false -Wrestrict in GCC 12)
    s << format_ << " mesh ";
    if (m.mName.length > 0) s << "'" << m.mName.C_Str() << "' ";
    s << what << " " << index << " has a component that is not a finite number";
    throw InputError(path_, "", s.str());
  }

  int materialOf(unsigned index) {
    if (!convert_ || index >= scene_.mNumMaterials) return -1;
    if (converted_.size() < scene_.mNumMaterials) converted_.assign(scene_.mNumMaterials, -2);
    if (converted_[index] == -2)
      converted_[index] = convert_(*scene_.mMaterials[index], index, mesh_);
    return converted_[index];
  }

  const aiScene& scene_;
  const std::string& path_;
  const char* format_;
  const AssimpMaterialConverter& convert_;
  TriangleMesh& mesh_;
  std::vector<int> converted_;  // material index in mesh_, -1 none, -2 not converted yet
};

}  // namespace

TriangleMesh importWithAssimp(const std::string& path, const char* format,
                              const AssimpMaterialConverter& convertMaterial) {
  TriangleMesh mesh;
  std::vector<std::string> opened;
  Assimp::Importer importer;
  importer.SetIOHandler(new RecordingIOSystem(opened));  // the importer owns and frees it
  // Polygons to triangles, and Assimp's own consistency checks (face indices
  // in range, among others). Nothing else: no vertex welding, no generated
  // normals, so the triangles are the file's.
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_ValidateDataStructure);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw InputError(path, "",
                     std::string("cannot read ") + format + ": " + importer.GetErrorString());

  Flattener flatten(*scene, path, format, convertMaterial, mesh);
  flatten.node(*scene->mRootNode, glm::dmat4(1.0));
  if (mesh.faces.empty())
    throw InputError(path, "", std::string("has no triangles (") + format + ")");
  if (flatten.skippedPrimitives > 0)
    mesh.warnings.push_back(std::to_string(flatten.skippedPrimitives) +
                            " point and line primitives ignored (only triangles are rendered)");
  if (mesh.normals.empty()) mesh.faceNormals.clear();
  if (mesh.uvs.empty()) mesh.faceUvs.clear();

  const std::filesystem::path self = std::filesystem::weakly_canonical(path);
  for (const std::string& file : opened) {
    const bool known =
        std::find(mesh.extraFiles.begin(), mesh.extraFiles.end(), file) != mesh.extraFiles.end();
    if (!known && std::filesystem::weakly_canonical(file) != self) mesh.extraFiles.push_back(file);
  }
  return mesh;
}

}  // namespace gspm
