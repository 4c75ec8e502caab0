// The triangle list every mesh format is read into (TriangleMesh), and
// Wavefront OBJ/MTL loading (through tinyobjloader) into it, with gspm
// materials. Rejects what tinyobjloader would silently accept:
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
  std::vector<glm::ivec3> faces;  // triangulated, indices into vertices
  // Shading normals (unit, pointing to the side the winding's normal points
  // to or near it); faceNormals[f] indexes them per corner, -1 where the
  // file gives none. Empty faceNormals: no face has normals.
  std::vector<glm::vec3> normals;
  std::vector<glm::ivec3> faceNormals;
  // Texture coordinates (OBJ convention: v up), indexed as normals are.
  std::vector<glm::vec2> uvs;
  std::vector<glm::ivec3> faceUvs;
  std::vector<int> faceMaterial;    // index into materials, -1 where the file gives none
  std::vector<Material> materials;  // named as in the file
  // Per material: the diffuse albedo texture's path ("" none); the material's
  // textureScale says what it is multiplied by.
  std::vector<std::string> materialTextures;
  std::vector<std::string> extraFiles;  // files read besides the mesh (MTL, glTF buffers)
  std::vector<std::string> warnings;    // what of the file was ignored, one line each
};

// Loads `objPath` (and the MTL files it names, searched beside it).
// Throws InputError naming the scene file for a missing OBJ and the OBJ file
// for bad content.
//
// MTL entries become gspm materials: Kd is the diffuse albedo; Ke > 0 makes
// the material emissive (radiance Ke, albedo Kd); illum 5 is a mirror (tint
// Ks, or white if Ks is black); illum 4, 6 or 7 is a dielectric with ior Ni
// (1.5 when Ni is absent, which tinyobjloader reports as 1) and tint Tf
// (white if Tf is black). map_Kd (relative to the MTL's folder) replaces Kd
// as the diffuse albedo, read at the faces' vt.
TriangleMesh loadObj(const std::string& objPath, const MeshReference& ref);

}  // namespace gspm
