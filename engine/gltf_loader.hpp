// glTF 2.0 meshes (.gltf with its .bin buffers, or one .glb) through Assimp.
#pragma once

#include <string>

#include "engine/mesh_loader.hpp"

namespace gspm {

// Reads every mesh the default scene's node tree instances, placed by the
// nodes' transforms (matrix or translation, rotation, scale), with their
// normals and first texture coordinates. Materials become diffuse ones of
// albedo baseColorFactor (rgb) times baseColorTexture (an image file beside
// the glTF; one embedded in a .glb or a data: URI is not read, with a
// warning), emissive where emissiveFactor is not black (radiance
// emissiveFactor, which glTF caps at 1: Assimp 5.2 does not read
// KHR_materials_emissive_strength). What else a material holds (metallic,
// alpha, the other textures) is ignored with a warning. A primitive without
// material needs the shape's "material". Throws InputError naming `path`:
// not glTF 2.0, bad JSON, a missing buffer, an accessor out of range, a
// base colour outside [0, 1], no triangles.
TriangleMesh loadGltf(const std::string& path);

}  // namespace gspm
