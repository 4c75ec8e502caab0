// The choice of mesh loader by extension.
#include "engine/mesh_file.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "engine/error.hpp"
#include "engine/gltf_loader.hpp"
#include "engine/ply_loader.hpp"

namespace gspm {

TriangleMesh loadMeshFile(const std::string& path, const MeshReference& ref) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  const bool known = ext == ".obj" || ext == ".ply" || ext == ".gltf" || ext == ".glb";
  if (!known)
    throw InputError(ref.sceneFile, ref.jsonPointer,
                     "mesh file '" + path + "' has extension '" + ext +
                         "'; gspm reads .obj, .ply, .gltf and .glb",
                     ref.line);
  // A missing file is the scene's fault, not the mesh's.
  if (!std::ifstream(path) || std::filesystem::is_directory(path))
    throw InputError(ref.sceneFile, ref.jsonPointer, "cannot open mesh file '" + path + "'",
                     ref.line);
  if (ext == ".obj") return loadObj(path, ref);  // which names the scene itself
  try {
    return ext == ".ply" ? loadPly(path) : loadGltf(path);
  } catch (const InputError& e) {
    // The mesh's error, and which scene's shape loads it.
    throw InputError(e.file(), e.jsonPath(),
                     e.message() + " (mesh of " + ref.sceneFile + " " + ref.jsonPointer + ")",
                     e.line());
  }
}

}  // namespace gspm
