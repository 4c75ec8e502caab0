// The scenes of `gspm bench gather`, generated in code so that no large mesh
// is committed: the Cornell box (scenes/cornell-box.json); the box with a
// tessellated UV sphere of radius 100 at (278, 120, 150) of about 1k, 10k,
// 100k and 1M triangles (white, like the walls); and the box filled with a
// grid of small boxes, where most geometry is hidden from any point (heavy
// occlusion). writeScaleScene() writes one as JSON + OBJ, for `gspm compare`
// and `gspm render` (scenes/scale/README.md).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "engine/scene.hpp"

namespace gspm {

// A triangle mesh in scene (world) coordinates. The coordinates are float so
// that an OBJ written with 9 significant digits reads back bit for bit.
struct GeneratedMesh {
  std::vector<Vec3> vertices;
  std::vector<glm::uvec3> faces;  // indices into vertices; normals out by the right-hand rule
};

// UV sphere: `stacks` bands from pole to pole, `slices` around; a triangle
// fan at each pole and two triangles per quad between: 2 slices (stacks - 1)
// triangles. slices >= 3, stacks >= 2.
GeneratedMesh uvSphere(const Vec3& centre, float radius, int slices, int stacks);
size_t uvSphereTriangleCount(int slices, int stacks);

// Axis-aligned boxes of `fill` x the cell size, centred in the cells of an
// n x n x n grid over [lo, hi], 12 triangles each, normals out; a box whose
// bounds overlap one of `keepOut` (pairs lo, hi) is left out.
GeneratedMesh boxGrid(const Vec3& lo, const Vec3& hi, int n, float fill,
                      const std::vector<Bounds>& keepOut);

struct ScaleSceneSpec {
  std::string name;  // e.g. "sphere-100k"
  enum class Kind { Cornell, Sphere, Boxes } kind = Kind::Cornell;
  int slices = 0, stacks = 0;  // Sphere
  int grid = 0;                // Boxes: boxes per side of the grid
  float fill = 0.0f;           // Boxes: box edge / cell edge
};

// Every scale scene in benchmark order: cornell, sphere-1k, sphere-10k,
// sphere-100k, sphere-1m, occlusion.
const std::vector<ScaleSceneSpec>& scaleSceneSpecs();
std::string scaleSceneNames();  // "cornell, sphere-1k, ..."
// The spec of that name; throws InputError listing the names on an unknown one.
const ScaleSceneSpec& scaleSceneSpec(const std::string& name);

struct ScaleScene {
  std::string name;          // the spec's
  std::string description;   // one line: what was added, with its exact triangle count
  Scene scene;               // finalized; the added mesh's triangles come after the box's
  size_t meshTriangles = 0;  // of the added mesh (0 for cornell)
};

// The generated mesh of a spec (empty for cornell), in the Cornell box
// `cornell` (loaded from cornellPath; its shapes' bounds keep the boxes out
// of the two blocks).
GeneratedMesh scaleSceneMesh(const ScaleSceneSpec& spec, const Scene& cornell);

// `cornellPath` is scenes/cornell-box.json; throws InputError if it cannot
// be read. The scene is what loadScene() reads from the files that
// writeScaleScene() writes (same triangles, same order, same coordinates).
ScaleScene makeScaleScene(const ScaleSceneSpec& spec, const std::string& cornellPath);

// Writes DIR/<name>.json (the Cornell box's file with the mesh added as an
// "obj" shape of material "white") and DIR/<name>.obj; returns the paths
// written. DIR must exist.
std::vector<std::string> writeScaleScene(const ScaleSceneSpec& spec, const std::string& cornellPath,
                                         const std::string& dir);

}  // namespace gspm
