// A shape's mesh file, read by the loader its extension names.
#pragma once

#include <string>

#include "engine/mesh_loader.hpp"

namespace gspm {

// .obj (mesh_loader.hpp, tinyobjloader), .ply (ply_loader.hpp), .gltf and
// .glb (gltf_loader.hpp), in any letter case. Throws InputError naming the
// scene's reference for a missing file or another extension, and the mesh
// file for bad content.
TriangleMesh loadMeshFile(const std::string& path, const MeshReference& ref);

}  // namespace gspm
