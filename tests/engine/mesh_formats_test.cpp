// PLY and glTF meshes: the same triangles as the OBJ of the same mesh, glTF
// node transforms and materials, and every bad file an InputError naming it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "engine/error.hpp"
#include "engine/mesh_file.hpp"
#include "engine/scene_loader.hpp"
#include "tests/support/mesh_files.hpp"
#include "tests/support/scratch_folder.hpp"

namespace gspm {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::GltfOptions;
using test::IndexedMesh;

fs::path scratch() {
  static const fs::path d = [] {
    const fs::path p = test::freshFolder("gspm-mesh-formats");
    // The buffer of triangleGltf() below: three corners, then the indices.
    const float corners[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const uint32_t indices[3] = {0, 1, 2};
    std::ofstream bin(p / "tri.bin", std::ios::binary);
    bin.write(reinterpret_cast<const char*>(corners), sizeof corners);
    bin.write(reinterpret_cast<const char*>(indices), sizeof indices);
    return p;
  }();
  return d;
}

std::string sceneWithMesh(const std::string& file, bool withMaterial = true) {
  json shape = {{"type", "mesh"}, {"file", file}};
  if (withMaterial) shape["material"] = "white";
  json scene = {{"camera", {{"position", {0, 0, 5}}, {"look_at", {0, 0, 0}}}},
                {"materials", {{"white", {{"type", "diffuse"}, {"albedo", {0.8, 0.8, 0.8}}}}}},
                {"shapes", json::array({shape})}};
  return scene.dump();
}

Scene loadWithMesh(const std::string& file, bool withMaterial = true) {
  return parseScene(sceneWithMesh(file, withMaterial), "scene.json", scratch().string(),
                    engineSettingDescriptions());
}

std::string errorOf(const std::string& file, bool withMaterial = true) {
  try {
    loadWithMesh(file, withMaterial);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << file << " loaded without error";
  return "";
}

void expectSameTriangles(const Scene& a, const Scene& b, float tolerance) {
  ASSERT_EQ(a.triangleCount(), b.triangleCount());
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.cornerNormal.size(), b.cornerNormal.size());
  EXPECT_EQ(a.triangles, b.triangles);
  for (size_t i = 0; i < a.positions.size(); ++i) {
    if (tolerance == 0.0f) {
      ASSERT_EQ(a.positions[i], b.positions[i]) << "corner " << i;
      ASSERT_EQ(a.cornerNormal[i], b.cornerNormal[i]) << "corner " << i;
    } else {
      ASSERT_LE(glm::length(a.positions[i] - b.positions[i]), tolerance) << "corner " << i;
      ASSERT_LE(glm::length(a.cornerNormal[i] - b.cornerNormal[i]), tolerance) << "corner " << i;
    }
  }
}

class SameMesh : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const IndexedMesh sphere = test::makeSphere(12, 24);
    test::writeObj((scratch() / "sphere.obj").string(), sphere);
    test::writePly((scratch() / "sphere-binary.ply").string(), sphere, true);
    test::writePly((scratch() / "sphere-ascii.ply").string(), sphere, false);
    test::writeGltf((scratch() / "sphere.gltf").string(), sphere);
    GltfOptions glb;
    glb.binary = true;
    test::writeGltf((scratch() / "sphere.glb").string(), sphere, glb);
  }
};

TEST_F(SameMesh, BinaryPlyGltfAndGlbGiveTheObjsSceneExactly) {
  const Scene obj = loadWithMesh("sphere.obj");
  EXPECT_EQ(obj.triangleCount(), 2u * 12 * 24);
  ASSERT_EQ(obj.cornerNormal.size(), obj.positions.size()) << "the OBJ's vn are read";
  for (const char* file : {"sphere-binary.ply", "sphere.gltf", "sphere.glb"}) {
    SCOPED_TRACE(file);
    expectSameTriangles(loadWithMesh(file), obj, 0.0f);
  }
}

TEST_F(SameMesh, AsciiPlyGivesTheObjsSceneToFloatRounding) {
  // Assimp's ASCII number parser is not correctly rounded: 1 ulp at 1.
  expectSameTriangles(loadWithMesh("sphere-ascii.ply"), loadWithMesh("sphere.obj"), 2.4e-7f);
}

TEST_F(SameMesh, FilesReadAreRecordedForTheReferenceCache) {
  const Scene gltf = loadWithMesh("sphere.gltf");
  ASSERT_EQ(gltf.meshFiles.size(), 2u);
  EXPECT_EQ(fs::path(gltf.meshFiles[0]).filename(), "sphere.gltf");
  EXPECT_EQ(fs::path(gltf.meshFiles[1]).filename(), "sphere.gltf.bin");
  EXPECT_EQ(loadWithMesh("sphere-binary.ply").meshFiles.size(), 1u);
}

TEST_F(SameMesh, TheObjShapeNameReadsEveryFormatToo) {
  json scene = json::parse(sceneWithMesh("sphere.glb"));
  scene["shapes"][0]["type"] = "obj";
  EXPECT_EQ(parseScene(scene.dump(), "scene.json", scratch().string(), engineSettingDescriptions())
                .triangleCount(),
            2u * 12 * 24);
}

// One triangle in the z = 0 plane: (0,0,0), (1,0,0), (0,1,0), normal +z.
IndexedMesh oneTriangle() {
  IndexedMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.faces = {{0, 1, 2}};
  return m;
}

TEST(GltfNodes, TransformsOfTheNodeTreePlaceTheMesh) {
  GltfOptions o;
  // Root: scale 2; child: translate (5, 0, 0) and a quarter turn about +z
  // (quaternion x, y, z, w); the mesh on the child. World = S * T * R * p.
  o.nodes = json::array({{{"children", {1}}, {"scale", {2, 2, 2}}},
                         {{"mesh", 0},
                          {"translation", {5, 0, 0}},
                          {"rotation", {0, 0, std::sqrt(0.5), std::sqrt(0.5)}}}});
  test::writeGltf((scratch() / "nodes.gltf").string(), oneTriangle(), o);
  const Scene s = loadWithMesh("nodes.gltf");
  ASSERT_EQ(s.triangleCount(), 1u);
  // (1,0,0) -> R -> (0,1,0) -> T -> (5,1,0) -> S -> (10,2,0); (0,1,0) -> (-1,0,0) -> (8,0,0).
  const glm::dvec3 expected[3] = {{10, 0, 0}, {10, 2, 0}, {8, 0, 0}};
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3 world = s.frame.toWorld(s.vertex(0, k));
    EXPECT_NEAR(world.x, expected[k].x, 1e-5) << k;
    EXPECT_NEAR(world.y, expected[k].y, 1e-5) << k;
    EXPECT_NEAR(world.z, expected[k].z, 1e-5) << k;
  }
  EXPECT_NEAR(s.faceNormal[0].z, 1.0f, 1e-6f);
}

TEST(GltfNodes, AMatrixNodeAndTwoInstancesOfOneMesh) {
  GltfOptions o;
  // Column-major 4x4: translate (0, 0, -3).
  o.nodes =
      json::array({{{"mesh", 0}},
                   {{"mesh", 0}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -3, 1}}}});
  o.scenes = json::array({{{"nodes", {0, 1}}}});
  o.binary = true;
  test::writeGltf((scratch() / "instances.glb").string(), oneTriangle(), o);
  const Scene s = loadWithMesh("instances.glb");
  ASSERT_EQ(s.triangleCount(), 2u);
  double zs[2];
  for (uint32_t t = 0; t < 2; ++t) zs[t] = s.frame.toWorld(s.vertex(t, 0)).z;
  EXPECT_EQ(std::min(zs[0], zs[1]), -3.0);
  EXPECT_EQ(std::max(zs[0], zs[1]), 0.0);
}

TEST(GltfNodes, AMirroringScaleKeepsTheFaceNormalOnTheSameSide) {
  IndexedMesh m = oneTriangle();
  m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  GltfOptions o;
  o.nodes = json::array({{{"mesh", 0}, {"scale", {-1, 1, 1}}}});
  test::writeGltf((scratch() / "mirror.gltf").string(), m, o);
  const Scene s = loadWithMesh("mirror.gltf");
  EXPECT_NEAR(s.faceNormal[0].z, 1.0f, 1e-6f);
  EXPECT_NEAR(s.shadingNormal(0, 0.3f, 0.3f).z, 1.0f, 1e-6f);
  EXPECT_NEAR(s.frame.toWorld(s.vertex(0, 0)).x + s.frame.toWorld(s.vertex(0, 1)).x +
                  s.frame.toWorld(s.vertex(0, 2)).x,
              -1.0, 1e-6);
}

TEST(GltfMaterials, BaseColourAndEmissiveFactorsBecomeMaterials) {
  GltfOptions o;
  o.materials = json::array({{{"name", "lamp"},
                              {"pbrMetallicRoughness",
                               {{"baseColorFactor", {0.25, 0.5, 0.75, 1}}, {"metallicFactor", 0}}},
                              {"emissiveFactor", {1, 0.5, 0}}}});
  test::writeGltf((scratch() / "lamp.gltf").string(), oneTriangle(), o);
  const Scene s = loadWithMesh("lamp.gltf", false);
  const Material& m = s.materialOf(0);
  EXPECT_EQ(m.name, "lamp.gltf:lamp");
  EXPECT_EQ(m.kind->name, "emissive");
  EXPECT_EQ(m.albedo, Color(0.25f, 0.5f, 0.75f));
  EXPECT_EQ(m.radiance, Color(1.0f, 0.5f, 0.0f));
  EXPECT_TRUE(s.loadWarnings.empty());
}

TEST(GltfMaterials, WhatIsNotReadIsAWarningNamingTheFile) {
  GltfOptions o;
  o.materials = json::array(
      {{{"name", "steel"}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.5, 0.5, 1}}}}}});
  test::writeGltf((scratch() / "steel.gltf").string(), oneTriangle(), o);
  const Scene s = loadWithMesh("steel.gltf", false);
  EXPECT_EQ(s.materialOf(0).kind->name, "diffuse");
  ASSERT_EQ(s.loadWarnings.size(), 1u);
  EXPECT_NE(s.loadWarnings[0].find("steel.gltf: material 'steel': ignored metallicFactor 1"),
            std::string::npos)
      << s.loadWarnings[0];
}

TEST(GltfMaterials, APrimitiveWithoutMaterialNeedsTheShapes) {
  GltfOptions o;
  o.materials = json::array();
  test::writeGltf((scratch() / "bare.gltf").string(), oneTriangle(), o);
  EXPECT_EQ(loadWithMesh("bare.gltf").materialOf(0).name, "white");
  EXPECT_NE(errorOf("bare.gltf", false).find("has no material in the file"), std::string::npos);
}

TEST(GltfMaterials, ABaseColourAboveOneIsAnError) {
  GltfOptions o;
  o.materials = json::array(
      {{{"name", "hot"}, {"pbrMetallicRoughness", {{"baseColorFactor", {1.5, 0.5, 0.5, 1}}}}}});
  test::writeGltf((scratch() / "hot.gltf").string(), oneTriangle(), o);
  EXPECT_NE(errorOf("hot.gltf", false)
                .find("hot.gltf: material 'hot': baseColorFactor must be in [0, 1], got 1.5"),
            std::string::npos);
}

// ---- bad files: one message naming the file and what is wrong ---------------

void writeText(const std::string& name, const std::string& text) {
  std::ofstream(scratch() / name, std::ios::binary) << text;
}

std::string plyHeader(int vertices, int faces) {
  return "ply\nformat ascii 1.0\nelement vertex " + std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
         std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n";
}

struct BadFile {
  const char* name;
  std::string content;
  const char* message;  // expected in the error, after the file's path
};

class BadMeshFile : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadMeshFile, IsOneInputErrorNamingTheFile) {
  const BadFile& bad = GetParam();
  writeText(bad.name, bad.content);
  const std::string e = errorOf(bad.name);
  EXPECT_NE(e.find((scratch() / bad.name).string() + ": "), std::string::npos) << e;
  EXPECT_NE(e.find(bad.message), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

INSTANTIATE_TEST_SUITE_P(
    Ply, BadMeshFile,
    ::testing::Values(
        BadFile{"not-ply.ply", "v 0 0 0\n", "is not a PLY file"},
        BadFile{"short.ply", plyHeader(3, 1) + "0 0 0\n1 0 0\n3 0 1 2\n",
                "PLY data has 3 lines, the header declares 4 elements"},
        BadFile{
            "index.ply", plyHeader(3, 1) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n",
            "cannot read PLY: Validation failed: aiMesh::mFaces[0]::mIndices[2] is out of range"},
        BadFile{"nan.ply", plyHeader(3, 1) + "0 nan 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                "vertex 0 has a component that is not a finite number"},
        BadFile{"no-faces.ply", plyHeader(3, 0) + "0 0 0\n1 0 0\n0 1 0\n", "contains no faces"},
        BadFile{"binary-cut.ply",
                "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                "property float y\nproperty float z\nelement face 1\n"
                "property list uchar int vertex_indices\nend_header\n" +
                    std::string(20, '\0'),
                "cannot read PLY"}));

json triangleGltf() {
  return json::parse(R"({"asset": {"version": "2.0"},
    "buffers": [{"uri": "tri.bin", "byteLength": 48}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 12}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                   "min": [0, 0, 0], "max": [1, 1, 0]},
                  {"bufferView": 1, "componentType": 5125, "count": 3, "type": "SCALAR"}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
    "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0})");
}

std::string gltfWith(const std::function<void(json&)>& change) {
  json g = triangleGltf();
  change(g);
  return g.dump();
}

INSTANTIATE_TEST_SUITE_P(
    Gltf, BadMeshFile,
    ::testing::Values(
        BadFile{"syntax.gltf", "{\"asset\": ", "is not glTF: its JSON does not parse"},
        BadFile{"version1.gltf", R"({"asset": {"version": "1.0"}})", "gspm reads glTF 2.0"},
        BadFile{"text.glb", R"({"asset": {"version": "2.0"}})", "is not a binary glTF"},
        BadFile{"version1.glb", std::string("glTF\x01\0\0\0", 8), "is a version 1 binary glTF"},
        BadFile{"missing-bin.gltf",
                gltfWith([](json& g) { g["buffers"][0]["uri"] = "no-such.bin"; }),
                "could not open referenced file \"no-such.bin\""},
        BadFile{"accessor.gltf", gltfWith([](json& g) { g["accessors"][0]["count"] = 30; }),
                "Accessor"},
        BadFile{"reference.gltf",
                gltfWith([](json& g) { g["meshes"][0]["primitives"][0]["indices"] = 7; }),
                "Array index 7 is out of bounds (2) for \"accessors\""}));

TEST(MeshFile, AnUnknownExtensionNamesTheSceneAndTheFormatsRead) {
  writeText("mesh.stl", "solid x\n");
  EXPECT_NE(errorOf("mesh.stl").find("scene.json:1: /shapes/0/file: mesh file"), std::string::npos);
  EXPECT_NE(errorOf("mesh.stl").find("has extension '.stl'; gspm reads .obj, .ply, .gltf and .glb"),
            std::string::npos);
}

TEST(MeshFile, AMissingFileIsTheScenesError) {
  EXPECT_NE(errorOf("no-such.ply").find("scene.json:1: /shapes/0/file: cannot open mesh file"),
            std::string::npos);
}

}  // namespace
}  // namespace gspm
