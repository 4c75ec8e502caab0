// Wavefront OBJ/MTL loading (through tinyobjloader) into a plain triangle list
// with gspm materials. Rejects what tinyobjloader would silently accept:
// NaN/Inf or unparsable vertex coordinates, out-of-range face indices and
// MTL values outside what the materials allow.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "engine/scene.hpp"

namespace gspm {

// Where the scene file refers to the mesh, for errors about the reference
// itself (a missing file is the scene's fault, not the OBJ's).
struct MeshReference {
  std::string sceneFile;
  std::string jsonPointer;  // of the "file" key, e.g. "/shapes/4/file"
  int line = 0;
};

struct TriangleMesh {
  std::vector<glm::dvec3> vertices;
  std::vector<glm::ivec3> faces;      // triangulated, indices into vertices
  std::vector<int> faceMaterial;      // index into materials, -1 where no usemtl applies
  std::vector<Material> materials;    // from the MTL, named as in the MTL
  std::vector<std::string> mtlFiles;  // the MTL files read, in reading order
};

// Loads `objPath` (and the MTL files it names, searched beside it).
// Throws InputError naming the scene file for a missing OBJ and the OBJ file
// for bad content.
//
// MTL entries become gspm materials: Kd is the diffuse albedo; Ke > 0 makes
// the material emissive (radiance Ke, albedo Kd); illum 5 is a mirror (tint
// Ks, or white if Ks is black); illum 4, 6 or 7 is a dielectric with ior Ni
// (1.5 when Ni is absent, which tinyobjloader reports as 1) and tint Tf
// (white if Tf is black).
TriangleMesh loadObj(const std::string& objPath, const MeshReference& ref);

}  // namespace gspm
