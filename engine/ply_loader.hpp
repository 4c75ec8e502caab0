// PLY meshes (ASCII and binary, as scanners write them) through Assimp.
#pragma once

#include <string>

#include "engine/mesh_loader.hpp"

namespace gspm {

// Reads vertex positions, normals (nx, ny, nz) and faces (polygons become
// fans of triangles). PLY has no materials: the shape must name one. Vertex
// colours and other properties are ignored with a warning. Throws InputError
// naming `path`: not a PLY file, data shorter than its header declares,
// indices out of range, non-finite numbers, no triangles.
TriangleMesh loadPly(const std::string& path);

}  // namespace gspm
