// Runs Assimp on one mesh file (PLY, glTF) and flattens what it read into a
// TriangleMesh: every mesh instance of the node tree placed by its node's
// transform (in double), normals through the inverse transpose, winding
// reversed under a mirroring transform. The format's loader checks what
// Assimp does not and converts the materials.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/mesh_loader.hpp"

struct aiMaterial;

namespace gspm {

// One of the file's materials as a gspm material, or -1 for none (the
// shape's "material" must then be given); may add warnings.
using AssimpMaterialConverter =
    std::function<int(const aiMaterial& material, unsigned index, TriangleMesh& mesh)>;

// `format` names the format in messages ("PLY", "glTF"). Without a converter
// no face has a material. Throws InputError naming `path` for anything
// Assimp refuses, non-finite numbers and a file without triangles.
TriangleMesh importWithAssimp(const std::string& path, const char* format,
                              const AssimpMaterialConverter& convertMaterial);

}  // namespace gspm
