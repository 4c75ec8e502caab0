// Textured diffuse albedo: bilinear lookup and its orientation, sRGB
// decoding, textures from JSON, MTL map_Kd and glTF, and a textured furnace
// against the constant albedo, through the path tracer and photon mapping.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "engine/camera.hpp"
#include "engine/error.hpp"
#include "engine/path_tracer.hpp"
#include "engine/renderer.hpp"
#include "engine/scene_loader.hpp"
#include "engine/surface.hpp"
#include "photon/photon_integrator.hpp"
#include "photon/render_settings_table.hpp"
#include "tests/support/mesh_files.hpp"
#include "tests/support/scratch_folder.hpp"
#include "tests/support/test_scenes.hpp"

namespace gspm {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const Color kRed(1, 0, 0), kGreen(0, 1, 0), kBlue(0, 0, 1), kWhite(1), kGrey(0.5f);

fs::path scratch() {
  static const fs::path d = test::freshFolder("gspm-texture");
  return d;
}

// Writes `image` with OIIO as `format` (UINT8 or UINT16 PNG; FLOAT EXR), values as given.
void writeImage(const fs::path& path, const Image& image, OIIO::TypeDesc format) {
  auto out = OIIO::ImageOutput::create(path.string());
  ASSERT_TRUE(out);
  OIIO::ImageSpec spec(image.width, image.height, 3, format);
  ASSERT_TRUE(out->open(path.string(), spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data()));
  out->close();
}

// 2x2: top row red, green; bottom row blue, white.
Image corners2x2() {
  Image im(2, 2);
  im.at(0, 0) = kRed;
  im.at(1, 0) = kGreen;
  im.at(0, 1) = kBlue;
  im.at(1, 1) = kWhite;
  return im;
}

void expectColor(const Color& got, const Color& want, float tolerance = 1e-6f) {
  EXPECT_NEAR(got.r, want.r, tolerance);
  EXPECT_NEAR(got.g, want.g, tolerance);
  EXPECT_NEAR(got.b, want.b, tolerance);
}

TEST(Texture, BilinearLookupWithUvZeroAtTheBottomLeft) {
  const Texture t(corners2x2(), "corners");
  expectColor(t.lookup({0.25f, 0.75f}), kRed);  // texel centres
  expectColor(t.lookup({0.75f, 0.75f}), kGreen);
  expectColor(t.lookup({0.25f, 0.25f}), kBlue);
  expectColor(t.lookup({0.75f, 0.25f}), kWhite);
  expectColor(t.lookup({0.5f, 0.5f}), (kRed + kGreen + kBlue + kWhite) / 4.0f);
  expectColor(t.lookup({0.5f, 0.75f}), (kRed + kGreen) / 2.0f);
  // Repeated: one period over, and across the seam.
  expectColor(t.lookup({1.25f, -0.25f}), kRed);
  expectColor(t.lookup({0.0f, 0.75f}), (kRed + kGreen) / 2.0f);
  expectColor(t.mean(), (kRed + kGreen + kBlue + kWhite) / 4.0f);
}

TEST(Texture, IntegerImagesAreDecodedFromSrgbFloatOnesAreLinear) {
  Image half(4, 4);
  for (Color& c : half.pixels) c = kGrey;
  writeImage(scratch() / "half16.png", half, OIIO::TypeDesc::UINT16);
  writeImage(scratch() / "half.exr", half, OIIO::TypeDesc::FLOAT);
  // sRGB 0.5 is linear ((0.5 + 0.055) / 1.055)^2.4 = 0.21404.
  expectColor(Texture::load((scratch() / "half16.png").string()).lookup({0.3f, 0.6f}),
              Color(0.21404f), 2e-5f);
  expectColor(Texture::load((scratch() / "half.exr").string()).lookup({0.3f, 0.6f}), kGrey);
}

TEST(Texture, BadFilesAreOneErrorNamingThem) {
  try {
    Texture::load((scratch() / "no-such.png").string());
    ADD_FAILURE() << "loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((scratch() / "no-such.png").string() + ": texture:", 0),
              0u)
        << e.what();
  }
  Image bright(1, 1);
  bright.at(0, 0) = Color(2.0f);
  writeImage(scratch() / "bright.exr", bright, OIIO::TypeDesc::FLOAT);
  try {
    Texture::load((scratch() / "bright.exr").string());
    ADD_FAILURE() << "loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("texel (0, 0) is 2; an albedo must be in [0, 1]"),
              std::string::npos)
        << e.what();
  }
}

// A 4x4 texture, grey but for a red top-left texel.
void writeMarkedTexture(const fs::path& path) {
  Image im(4, 4);
  for (Color& c : im.pixels) c = kGrey;
  im.at(0, 0) = kRed;
  writeImage(path, im, OIIO::TypeDesc::FLOAT);
}

// The albedo seen through the camera near each corner of the image, top-left first.
std::vector<Color> albedoAtImageCorners(const Scene& s) {
  const EmbreeScene embree(s, 1);
  const Camera camera(s, 64, 64);
  std::vector<Color> out;
  for (const auto& [x, y] : {std::pair{4.0f, 4.0f}, {60.0f, 4.0f}, {4.0f, 60.0f}, {60.0f, 60.0f}}) {
    const Ray ray = camera.generateRay(x, y);
    const RayHit hit = embree.intersect(ray);
    EXPECT_TRUE(hit.hit());
    out.push_back(hit.hit() ? makeSurfaceHit(s, ray, hit).reflectance() : Color(-1.0f));
  }
  return out;
}

const char* kCameraAtQuad =
    R"("camera": {"position": [0.5, 0.5, 1.2], "look_at": [0.5, 0.5, 0], "fov": 40})";

// Near, not at, texel centres: bilinear filtering mixes in a few percent of
// the neighbours; a flipped or turned texture would show grey at the top-left.
void expectRedTopLeftOnly(const Scene& s) {
  const std::vector<Color> seen = albedoAtImageCorners(s);
  expectColor(seen[0], kRed, 0.05f);
  for (int k = 1; k < 4; ++k) expectColor(seen[size_t(k)], kGrey, 0.05f);
}

TEST(TexturedQuad, AppearsTheRightWayUpAndUnflipped) {
  writeMarkedTexture(scratch() / "marked.exr");
  // The quad's corners from bottom-left counter-clockwise, as seen from +z.
  const std::string scene = std::string("{") + kCameraAtQuad + R"(,
    "materials": {"m": {"type": "diffuse", "texture": "marked.exr"}},
    "shapes": [{"type": "quad", "vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
                "material": "m"}]})";
  const Scene s = parseScene(scene, "scene.json", scratch().string(), renderSettingDescriptions());
  ASSERT_EQ(s.textures.size(), 1u);
  EXPECT_EQ(s.meshFiles, std::vector<std::string>{(scratch() / "marked.exr").string()});
  expectRedTopLeftOnly(s);
}

TEST(TexturedQuad, FromAnObjWithMapKd) {
  writeMarkedTexture(scratch() / "marked.exr");
  std::ofstream(scratch() / "quad.mtl") << "newmtl m\nKd 0.3 0.3 0.3\nmap_Kd marked.exr\n";
  std::ofstream(scratch() / "quad.obj")
      << "mtllib quad.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
         "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3 4/4\n";
  const std::string scene =
      std::string("{") + kCameraAtQuad + R"(, "shapes": [{"type": "mesh", "file": "quad.obj"}]})";
  expectRedTopLeftOnly(
      parseScene(scene, "scene.json", scratch().string(), renderSettingDescriptions()));
}

TEST(TexturedQuad, FromAGltfBaseColourTexture) {
  writeMarkedTexture(scratch() / "marked.exr");
  test::IndexedMesh quad;
  quad.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  quad.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};  // written as glTF's (u, 1 - v)
  quad.faces = {{0, 1, 2}, {0, 2, 3}};
  test::GltfOptions o;
  o.materials = json::array(
      {{{"name", "m"},
        {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}, {"metallicFactor", 0}}}}});
  o.extra = {{"textures", json::array({{{"source", 0}}})},
             {"images", json::array({{{"uri", "marked.exr"}}})}};
  test::writeGltf((scratch() / "quad.gltf").string(), quad, o);
  const std::string scene =
      std::string("{") + kCameraAtQuad + R"(, "shapes": [{"type": "mesh", "file": "quad.gltf"}]})";
  const Scene s = parseScene(scene, "scene.json", scratch().string(), renderSettingDescriptions());
  EXPECT_TRUE(s.loadWarnings.empty()) << s.loadWarnings[0];
  expectRedTopLeftOnly(s);
}

// The floor of a small room under a light, its material `floor`; path traced.
Image renderFloor(const std::string& floor) {
  const std::string scene = R"({"camera": {"position": [0.5, 0.8, 1.5], "look_at": [0.5, 0, 0.5],
      "resolution": [24, 24]},
    "materials": {"floor": )" +
                            floor + R"(,
      "light": {"type": "emissive", "radiance": [5, 5, 5]}},
    "shapes": [{"type": "quad", "vertices": [[0, 0, 1], [1, 0, 1], [1, 0, 0], [0, 0, 0]],
                "material": "floor"},
               {"type": "quad", "vertices": [[0.3, 1, 0.3], [0.7, 1, 0.3], [0.7, 1, 0.7],
                [0.3, 1, 0.7]], "material": "light"}]})";
  const Scene s = parseScene(scene, "scene.json", scratch().string(), renderSettingDescriptions());
  return test::renderPath(s, {.width = 24, .height = 24, .spp = 4, .maxDepth = 8}).image;
}

TEST(TexturedAlbedo, AnSrgbHalfTextureRendersAsAlbedo0214) {
  Image half(8, 8);
  for (Color& c : half.pixels) c = kGrey;
  writeImage(scratch() / "half16.png", half, OIIO::TypeDesc::UINT16);
  const Image textured = renderFloor(R"({"type": "diffuse", "texture": "half16.png"})");
  const Image constant = renderFloor(R"({"type": "diffuse", "albedo": [0.2140, 0.2140, 0.2140]})");
  double sum = 0.0, largest = 0.0;
  for (size_t i = 0; i < textured.pixels.size(); ++i) {
    const double a = double(textured.pixels[i].g), b = double(constant.pixels[i].g);
    sum += b;
    largest = std::max(largest, std::fabs(a - b) / std::max(b, 1e-3));
  }
  ASSERT_GT(sum, 0.0);
  // The same random numbers; only 0.21404 against 0.2140 (and bounces of it) differ.
  EXPECT_LT(largest, 5e-4);
}

// The furnace box with uvs on every wall and an albedo texture of constant `a`.
Scene texturedFurnace(float a, float Le) {
  const Scene plain = test::makeFurnaceBox(a, Le);
  Scene s;
  s.materials = plain.materials;
  s.shapeNames = plain.shapeNames;
  s.camera = plain.camera;
  Image constant(3, 3);
  for (Color& c : constant.pixels) c = Color(a);
  s.textures.emplace_back(constant, "constant");
  s.materials[0].texture = 0;
  s.materials[0].albedo = Color(1.0f);  // what a lookup without uv would give: must not be used
  for (uint32_t t = 0; t < plain.triangleCount(); ++t) {
    Scene::Corners c;
    c.uvs = std::array<Vec2, 3>{Vec2(0.1f, 0.2f), Vec2(0.9f, 0.3f), Vec2(0.4f, 0.8f)};
    s.addTriangle(glm::dvec3(plain.vertex(t, 0)), glm::dvec3(plain.vertex(t, 1)),
                  glm::dvec3(plain.vertex(t, 2)), c, 0, 0);
  }
  s.finalize();
  return s;
}

TEST(TexturedAlbedo, FurnaceWithAConstantTextureIsTheConstantAlbedosFurnace) {
  const float a = 0.5f, Le = 1.0f;
  for (const bool textured : {false, true}) {
    const Scene s = textured ? texturedFurnace(a, Le) : test::makeFurnaceBox(a, Le);
    const Image image = test::renderPath(s, {.spp = 64, .maxDepth = 256, .threads = 0}).image;
    double mean = 0.0;
    for (const Color& c : image.pixels) mean += double(c.g) / double(image.pixels.size());
    const double expected = double(Le) / (1.0 - double(a));
    EXPECT_NEAR(mean, expected, 0.01 * expected) << (textured ? "textured" : "constant");
  }
}

// Photon mapping, gather none: the photon tracer's albedo at each hit and the
// camera hit's. The density estimate's bias near the box's edges is the same
// for both, so they agree more closely than either with Le / (1 - a).
double photonFurnaceMean(const Scene& s) {
  const EmbreeScene embree(s, 0);
  const LightSampler lights(s);
  RenderSettings rs;
  rs.integrator = IntegratorKind::Photon;
  rs.parts.get<GatherSettings>().method = GatherMethod::None;
  rs.parts.get<PhotonRenderSettings>().photons = 200000;
  rs.parts.get<PhotonRenderSettings>().causticPhotons = 0;
  PhotonIntegrator integrator(s, embree, lights, rs, true);
  RenderStats stats;
  integrator.prepare(stats);
  enableFlushToZero();
  return test::meanRadianceAround(integrator, Vec3(0.5f), 2000);
}

TEST(TexturedAlbedo, PhotonFurnaceWithAConstantTextureIsTheConstantAlbedos) {
  const float a = 0.5f, Le = 1.0f;
  const double textured = photonFurnaceMean(texturedFurnace(a, Le));
  const double constant = photonFurnaceMean(test::makeFurnaceBox(a, Le));
  std::printf("photon furnace: textured %.5f, constant %.5f, exact 2\n", textured, constant);
  EXPECT_NEAR(textured, constant, 0.002);
  EXPECT_NEAR(textured, 2.0, 0.05);
}

}  // namespace
}  // namespace gspm
