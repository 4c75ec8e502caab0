// Scene loading: the Cornell box as shipped, OBJ/MTL meshes, transforms, and
// that every kind of bad input is an InputError naming file, JSON path and line.
#include "engine/scene_loader.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>

#include "engine/error.hpp"
#include "engine/input_file.hpp"
#include "engine/json_reader.hpp"
#include "gather/gather_settings.hpp"
#include "photon/photon_render_settings.hpp"
#include "photon/render_settings_table.hpp"

namespace gspm {
namespace {

const std::string kSourceDir = GSPM_SOURCE_DIR;
const std::string kData = kSourceDir + "/tests/data/";

// What loading `file` throws; fails the test if it loads.
std::string loadError(const std::string& file) {
  try {
    loadScene(file, renderSettingDescriptions());
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << file << " loaded without error";
  return "";
}

std::string parseError(const std::string& json) {
  try {
    parseScene(json, "inline.json", kData, renderSettingDescriptions());
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "scene loaded without error:\n" << json;
  return "";
}

const char* kCamera = R"("camera": {"position": [0, 1, 5], "look_at": [0, 1, 0]})";

Vec3 centroid(const Scene& s, uint32_t tri) {
  return (s.vertex(tri, 0) + s.vertex(tri, 1) + s.vertex(tri, 2)) / 3.0f;
}

// ---- the Cornell box ---------------------------------------------------------

TEST(SceneLoaderCornellBox, Loads) {
  const Scene s = loadScene(kSourceDir + "/scenes/cornell-box.json", renderSettingDescriptions());
  // floor, back, 2 side walls, light: 1 quad each; ceiling: 4; blocks: 5 each.
  EXPECT_EQ(s.triangleCount(), 2u * (5 + 4 + 5 + 5));
  EXPECT_EQ(s.shapeNames.size(), 19u);
  ASSERT_EQ(s.materials.size(), 4u);
  EXPECT_TRUE(s.hasEmitters());
  EXPECT_FALSE(s.hasSpecular());
  EXPECT_EQ(s.settings.spp, 16);

  ASSERT_TRUE(s.camera.has_value());
  EXPECT_EQ(s.camera->position, glm::dvec3(278, 273, -800));
  EXPECT_EQ(s.camera->lookAt, glm::dvec3(278, 273, 0));
  EXPECT_EQ(s.camera->up, Vec3(0, 1, 0));
  EXPECT_NEAR(s.camera->fovYDegrees, 39.3077f, 1e-4f);
  EXPECT_EQ(s.camera->width, 512);
  EXPECT_EQ(s.camera->height, 512);

  int emissiveTriangles = 0;
  for (uint32_t t = 0; t < s.triangleCount(); ++t) {
    const Material& m = s.materialOf(t);
    if (m.name == "light") {
      ++emissiveTriangles;
      EXPECT_EQ(m.kind->name, "emissive");
      EXPECT_EQ(m.radiance, Color(17, 12, 4));
      EXPECT_EQ(m.albedo, Color(0.78f));
      // Emission is front-face only: the light must face down into the room.
      EXPECT_NEAR(s.faceNormal[t].y, -1.0f, 1e-6f);
    }
    if (m.name == "white") {
      EXPECT_EQ(m.albedo, Color(0.725f, 0.71f, 0.68f));
    }
  }
  EXPECT_EQ(emissiveTriangles, 2);
}

TEST(SceneLoaderCornellBox, NormalsPointIntoTheRoomAndOutOfTheBlocks) {
  const Scene s = loadScene(kSourceDir + "/scenes/cornell-box.json", renderSettingDescriptions());
  const Vec3 room(278.0f, 274.4f, 279.6f);
  const Vec3 shortBlock(186.0f, 82.5f, 168.5f), tallBlock(368.5f, 165.0f, 351.5f);
  for (uint32_t t = 0; t < s.triangleCount(); ++t) {
    const std::string& name = s.shapeNames[s.triangleShape[t]];
    const Vec3 c = centroid(s, t);
    const Vec3 n = s.faceNormal[t];
    EXPECT_GT(s.triangleArea[t], 0.0f) << name;
    if (name.rfind("short-block", 0) == 0)
      EXPECT_GT(glm::dot(n, c - shortBlock), 0.0f) << name;
    else if (name.rfind("tall-block", 0) == 0)
      EXPECT_GT(glm::dot(n, c - tallBlock), 0.0f) << name;
    else
      EXPECT_GT(glm::dot(n, room - c), 0.0f) << name;
  }
}

TEST(SceneLoaderCornellBox, LightFillsAHoleInTheCeiling) {
  // The light is not coplanar-overlapping the ceiling: no ceiling triangle's
  // interior reaches into the light's rectangle x 213..343, z 227..332.
  const Scene s = loadScene(kSourceDir + "/scenes/cornell-box.json", renderSettingDescriptions());
  float ceilingArea = 0.0f;
  for (uint32_t t = 0; t < s.triangleCount(); ++t) {
    const std::string& name = s.shapeNames[s.triangleShape[t]];
    if (name.rfind("ceiling", 0) != 0) continue;
    ceilingArea += s.triangleArea[t];
    const Vec3 c = centroid(s, t);
    EXPECT_FALSE(c.x > 213 && c.x < 343 && c.z > 227 && c.z < 332) << name;
    EXPECT_NEAR(s.faceNormal[t].y, -1.0f, 1e-6f) << name;
  }
  EXPECT_NEAR(ceilingArea, 556.0f * 559.2f - 130.0f * 105.0f, 1.0f);
}

// ---- meshes, defaults, transforms --------------------------------------------

TEST(SceneLoaderMesh, ObjAndMtl) {
  const Scene s = loadScene(kData + "mesh-scene.json", renderSettingDescriptions());
  // tiny.obj: a quad (2 triangles) and 3 triangles; no-material.obj: 1.
  ASSERT_EQ(s.triangleCount(), 6u);
  std::set<std::string> names;
  for (const Material& m : s.materials) names.insert(m.name);
  EXPECT_TRUE(names.count("tiny.obj:matte"));
  auto byName = [&](const std::string& n) -> const Material& {
    for (const Material& m : s.materials)
      if (m.name == n) return m;
    throw std::runtime_error("no material " + n);
  };
  EXPECT_EQ(byName("tiny.obj:matte").kind->name, "diffuse");
  EXPECT_EQ(byName("tiny.obj:matte").albedo, Color(0.5f, 0.25f, 0.125f));
  EXPECT_EQ(byName("tiny.obj:lamp").kind->name, "emissive");
  EXPECT_EQ(byName("tiny.obj:lamp").radiance, Color(2, 3, 4));
  EXPECT_EQ(byName("tiny.obj:glass").kind->name, "dielectric");
  EXPECT_FLOAT_EQ(byName("tiny.obj:glass").ior, 1.33f);
  EXPECT_EQ(byName("tiny.obj:chrome").kind->name, "mirror");
  EXPECT_EQ(byName("tiny.obj:chrome").albedo, Color(0.9f));
  EXPECT_TRUE(s.hasEmitters());
  EXPECT_TRUE(s.hasSpecular());
  // The first quad's triangles keep the OBJ's winding: normal +z.
  EXPECT_EQ(s.faceNormal[0], Vec3(0, 0, 1));
  EXPECT_EQ(s.materialOf(0).name, "tiny.obj:matte");
  // The second shape uses the override material and its own transform.
  EXPECT_EQ(s.materialOf(5).name, "grey");
  EXPECT_EQ(s.vertex(5, 0), Vec3(10, 0, 0));
  EXPECT_EQ(s.shapeNames[0], "tiny");
  EXPECT_EQ(s.shapeNames[1], "obj1");
}

// What a cache of renders must hash besides the scene file: each OBJ, then the
// MTL it named; no-material.obj names none.
TEST(SceneLoaderMesh, RecordsEveryMeshFileItRead) {
  const Scene s = loadScene(kData + "mesh-scene.json", renderSettingDescriptions());
  const std::vector<std::string> expected = {kData + "tiny.obj", kData + "tiny.mtl",
                                             kData + "no-material.obj"};
  EXPECT_EQ(s.meshFiles, expected);
  EXPECT_TRUE(loadScene(kSourceDir + "/scenes/cornell-box.json", renderSettingDescriptions())
                  .meshFiles.empty());
}

TEST(SceneLoaderDefaults, NoEmittersLoadsAndRenderDefaultsApply) {
  const Scene s = loadScene(kData + "no-emitters.json", renderSettingDescriptions());
  EXPECT_FALSE(s.hasEmitters());
  EXPECT_EQ(s.triangleCount(), 12u);
  const RenderSettings defaults;
  EXPECT_EQ(s.settings.integrator, defaults.integrator);
  EXPECT_EQ(s.settings.spp, defaults.spp);
  EXPECT_EQ(s.settings.parts.get<PhotonRenderSettings>().photons, PhotonRenderSettings{}.photons);
  EXPECT_EQ(s.settings.parts.get<GatherSettings>().samples, GatherSettings{}.samples);
  EXPECT_EQ(s.camera->width, 512);
  EXPECT_FLOAT_EQ(s.camera->fovYDegrees, CameraDesc{}.fovYDegrees);
}

TEST(SceneLoaderDefaults, EmptySceneLoads) {
  const Scene s = parseScene(std::string("{") + kCamera + "}", "inline.json", kData,
                             renderSettingDescriptions());
  EXPECT_EQ(s.triangleCount(), 0u);
  EXPECT_FALSE(s.hasEmitters());
}

TEST(SceneLoaderDefaults, RenderSettingsAreRead) {
  const Scene s = parseScene(std::string("{") + kCamera + R"(, "render": {
      "integrator": "photon", "spp": 3, "seed": 7, "max_depth": 5, "indirect": "single-bounce",
      "gather": "rays", "samples": "uniform:64", "photons": 2e5, "caustic_photons": 0,
      "k": 8, "max_radius": 0.25}})",
                             "inline.json", kData, renderSettingDescriptions());
  const RenderSettings& r = s.settings;
  EXPECT_EQ(r.integrator, IntegratorKind::Photon);
  EXPECT_EQ(r.spp, 3);
  EXPECT_EQ(r.seed, 7u);
  EXPECT_EQ(r.maxDepth, 5);
  const GatherSettings& g = r.parts.get<GatherSettings>();
  EXPECT_EQ(g.method, GatherMethod::Rays);
  EXPECT_EQ(g.samples, "uniform:64");
  const PhotonRenderSettings& p = r.parts.get<PhotonRenderSettings>();
  EXPECT_EQ(p.indirect, IndirectMode::SingleBounce);
  EXPECT_EQ(p.photons, 200000);
  EXPECT_EQ(p.causticPhotons, 0);
  EXPECT_EQ(p.k, 8);
  EXPECT_FLOAT_EQ(p.maxRadius, 0.25f);
}

// Issue 14: a bad "samples" spec is reported at load, at its file, JSON path
// and line, by the check the caller gives (the apps give the sample-set
// factory's); without one the loader only requires a non-empty string.
TEST(SceneLoaderDefaults, SamplesSpecIsCheckedAtLoad) {
  const std::string json =
      std::string("{") + kCamera + ",\n\"render\": {\n\"samples\": \"geodesic:150\"}}";
  SceneChecks checks;
  std::vector<std::string> seen;
  checks.samples = [&](const std::string& spec) {
    seen.push_back(spec);
    throw InputError("sample set \"" + spec + "\"", "", "not a dome count");
  };
  try {
    parseScene(json, "inline.json", kData, renderSettingDescriptions(), checks);
    ADD_FAILURE() << "loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "inline.json:3: /render/samples: sample set \"geodesic:150\": not a dome count");
    EXPECT_EQ(e.jsonPath(), "/render/samples");
  }
  EXPECT_EQ(seen, std::vector<std::string>{"geodesic:150"});
  EXPECT_EQ(parseScene(json, "inline.json", kData, renderSettingDescriptions())
                .settings.parts.get<GatherSettings>()
                .samples,
            "geodesic:150");
}

// Issue 14: a key given twice was read silently as its last value.
TEST(SceneLoaderErrors, DuplicateKeysNameTheKeyThePathAndBothLines) {
  EXPECT_EQ(parseError(std::string("{") + kCamera + ",\n\"render\": {\"spp\": 4,\n\"spp\": 8}}"),
            "inline.json:3: /render/spp: duplicate key 'spp' (first at line 2): a key may appear "
            "once per object");
  // Top level; a user-chosen name (materials); inside an array; the same key
  // spelled with an escape.
  EXPECT_NE(parseError(std::string("{") + kCamera + ", " + kCamera + "}")
                .find("inline.json:1: /camera: duplicate key 'camera'"),
            std::string::npos);
  EXPECT_NE(parseError(std::string("{") + kCamera +
                       R"(, "materials": {"m": {"type": "diffuse", "albedo": [1, 1, 1]},
                                          "m": {"type": "mirror"}}})")
                .find("inline.json:2: /materials/m: duplicate key 'm' (first at line 1)"),
            std::string::npos);
  EXPECT_NE(
      parseError(std::string("{") + kCamera + R"(, "shapes": [{"type": "box", "type": "quad"}]})")
          .find("/shapes/0/type: duplicate key 'type'"),
      std::string::npos);
  EXPECT_NE(parseError(std::string("{") + kCamera + R"(, "render": {"k": 4, "\u006b": 5}})")
                .find("/render/k: duplicate key 'k'"),
            std::string::npos);
  // The same key in different objects is no duplicate.
  EXPECT_NO_THROW(
      parseScene(std::string("{") + kCamera +
                     R"(, "materials": {"a": {"type": "mirror"}, "b": {"type": "mirror"}}})",
                 "inline.json", kData, renderSettingDescriptions()));
}

TEST(SceneLoaderBox, NormalsOutAndIn) {
  for (const char* mode : {"out", "in"}) {
    const Scene s =
        parseScene(std::string("{") + kCamera +
                       R"(, "materials": {"m": {"type": "diffuse", "albedo": [1, 1, 1]}},
          "shapes": [{"type": "box", "min": [-1, -2, -3], "max": [1, 2, 3], "material": "m",
                      "normals": ")" +
                       mode + R"("}]})",
                   "inline.json", kData, renderSettingDescriptions());
    ASSERT_EQ(s.triangleCount(), 12u);
    float area = 0.0f;
    for (uint32_t t = 0; t < 12; ++t) {
      const float outward = glm::dot(s.faceNormal[t], centroid(s, t));
      EXPECT_GT(std::string(mode) == "out" ? outward : -outward, 0.0f) << mode << " " << t;
      area += s.triangleArea[t];
    }
    EXPECT_FLOAT_EQ(area, 2.0f * (2 * 4 + 2 * 6 + 4 * 6));
  }
}

TEST(SceneLoaderTransform, SceneTransformMovesCameraAndGeometry) {
  const Scene plain =
      loadScene(kSourceDir + "/scenes/cornell-box.json", renderSettingDescriptions());
  for (const auto& scaleShift :
       {std::pair{1e-4, 0.0}, std::pair{1e6, 0.0}, std::pair{1.0, 1e6}, std::pair{-2.0, 3.0}}) {
    // Plain variables, not a structured binding: the lambdas below capture
    // them, which Clang 14 does not allow for bindings.
    const double scale = scaleShift.first, shift = scaleShift.second;
    // Splice a scene-wide transform into the Cornell box.
    std::ifstream in(kSourceDir + "/scenes/cornell-box.json");
    std::stringstream text;
    text << in.rdbuf();
    std::string json = text.str();
    json.insert(json.find('{') + 1, "\"transform\": {\"scale\": " + std::to_string(scale) +
                                        ", \"translate\": [" + std::to_string(shift) + ", 0, 0]},");
    const Scene s =
        parseScene(json, "scaled.json", kSourceDir + "/scenes", renderSettingDescriptions());
    ASSERT_EQ(s.triangleCount(), plain.triangleCount());
    auto moved = [&](const glm::dvec3& p) { return p * scale + glm::dvec3(shift, 0.0, 0.0); };
    // Local coordinates keep float's relative precision whatever the shift.
    const double tol = 1e-6 * std::fabs(scale) * 1000.0;
    auto near = [&](const glm::dvec3& a, const glm::dvec3& b) { return glm::length(a - b) <= tol; };
    EXPECT_TRUE(near(s.camera->position, moved(plain.camera->position))) << scale;
    EXPECT_TRUE(near(s.camera->lookAt, moved(plain.camera->lookAt))) << scale;
    for (uint32_t t = 0; t < s.triangleCount(); ++t) {
      // A mirroring scale swaps two corners to keep the normal's sense.
      EXPECT_TRUE(
          near(s.frame.toWorld(s.vertex(t, 0)), moved(plain.frame.toWorld(plain.vertex(t, 0)))))
          << scale << " " << t;
      EXPECT_NEAR(glm::dot(s.faceNormal[t], plain.faceNormal[t]), scale < 0 ? -1.0f : 1.0f, 1e-5f)
          << scale << " " << t;
    }
    // The Cornell box keeps its coordinates; moved by 1e6 it gets an origin
    // near it (local coordinates within a few box sizes of 0).
    EXPECT_TRUE(plain.frame.identity());
    EXPECT_EQ(s.frame.scale, 1.0);
    if (shift == 1e6) {
      EXPECT_GT(s.frame.origin.x, 0.99e6);
      EXPECT_LT(std::fabs(s.bounds.lo.x), 5e3f);
    }
    const double size = double(plain.size()) * std::fabs(scale);
    EXPECT_NEAR(double(s.size()) * s.frame.scale, size, 1e-5 * size);
  }
}

TEST(SceneLoaderTransform, ShapeTransformScaleRotateTranslate) {
  const Scene s = parseScene(std::string("{") + kCamera +
                                 R"(, "materials": {"m": {"type": "diffuse", "albedo": [1, 1, 1]}},
        "shapes": [{"type": "triangle", "material": "m", "vertices": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
                    "transform": {"scale": [2, 3, 4], "rotate_y": 90, "translate": [10, 20, 30]}}]})",
                             "inline.json", kData, renderSettingDescriptions());
  // (1,0,0) -> scale (2,0,0) -> rotate +90 about y (x -> -z) -> (0,0,-2) -> +t.
  EXPECT_EQ(s.frame.toWorld(s.vertex(0, 0)), glm::dvec3(10, 20, 28));
  EXPECT_EQ(s.frame.toWorld(s.vertex(0, 1)), glm::dvec3(10, 23, 30));
  EXPECT_EQ(s.frame.toWorld(s.vertex(0, 2)), glm::dvec3(14, 20, 30));
}

// ---- bad input -----------------------------------------------------------------

TEST(SceneLoaderErrors, JsonSyntaxError) {
  const std::string e = loadError(kData + "bad-syntax.json");
  EXPECT_NE(e.find("bad-syntax.json:4: "), std::string::npos) << e;
  EXPECT_NE(e.find("syntax error"), std::string::npos) << e;
}

TEST(SceneLoaderErrors, MisspelledKeyIsNamedWithSuggestion) {
  const std::string e = loadError(kData + "bad-misspelled-key.json");
  EXPECT_NE(e.find("bad-misspelled-key.json:5: /materials/white/albdo: unknown key 'albdo' "
                   "(did you mean 'albedo'?)"),
            std::string::npos)
      << e;
}

TEST(SceneLoaderErrors, UnknownOptionalKeyIsNamed) {
  const std::string e = parseError(std::string("{") + kCamera + R"(, "render": {"spp": 4,
    "photns": 10}})");
  EXPECT_NE(e.find("inline.json:2: /render/photns: unknown key 'photns' (did you mean 'photons'?)"),
            std::string::npos)
      << e;
  const std::string far = parseError(std::string("{") + kCamera + R"(, "colour": 1})");
  EXPECT_NE(far.find("/colour: unknown key 'colour' (known keys here:"), std::string::npos) << far;
}

TEST(SceneLoaderErrors, MissingMeshFileNamesTheSceneAndKey) {
  const std::string e = loadError(kData + "bad-missing-mesh.json");
  EXPECT_NE(e.find("bad-missing-mesh.json:6: /shapes/0/file: cannot open mesh file"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("does-not-exist.obj"), std::string::npos) << e;
}

TEST(SceneLoaderErrors, NanVertexInObj) {
  const std::string e = loadError(kData + "bad-nan-obj.json");
  EXPECT_NE(e.find("nan-vertex.obj:4: vertex 3 has a non-finite coordinate 'nan'"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("bad-nan-obj.json /shapes/0/file"), std::string::npos) << e;
}

TEST(SceneLoaderErrors, OverflowingNumberIsRejected) {
  const std::string e = loadError(kData + "bad-inf-number.json");
  EXPECT_NE(e.find("bad-inf-number.json:5: /materials/lamp/radiance/1: number overflows a double"),
            std::string::npos)
      << e;
}

TEST(SceneLoaderErrors, AlbedoOutOfRange) {
  const std::string e = loadError(kData + "bad-albedo-range.json");
  EXPECT_NE(
      e.find("bad-albedo-range.json:4: /materials/white/albedo/1: albedo[1] must be in [0, 1], "
             "got 1.5"),
      std::string::npos)
      << e;
}

TEST(SceneLoaderErrors, NoCamera) {
  const std::string e = loadError(kData + "bad-no-camera.json");
  EXPECT_NE(e.find("bad-no-camera.json:1: /camera: missing camera"), std::string::npos) << e;
}

TEST(SceneLoaderErrors, UnknownMaterialReference) {
  const std::string e = loadError(kData + "bad-unknown-material.json");
  EXPECT_NE(e.find("bad-unknown-material.json:7: /shapes/1/material: unknown material 'whte' "
                   "(did you mean 'white'?)"),
            std::string::npos)
      << e;
}

TEST(SceneLoaderErrors, BadEnumString) {
  const std::string e = loadError(kData + "bad-enum.json");
  EXPECT_NE(e.find("bad-enum.json:5: /render/integrator: integrator must be one of path, photon, "
                   "got 'bidir'"),
            std::string::npos)
      << e;
}

TEST(SceneLoaderErrors, MoreRangeAndTypeChecks) {
  const std::string cam = std::string("{") + kCamera;
  const std::string mat = R"(, "materials": {"m": {"type": "diffuse", "albedo": [1, 1, 1]}})";
  struct Case {
    std::string json, expected;
  };
  const Case cases[] = {
      {cam + R"(, "render": {"spp": 0}})", "/render/spp: spp must be in 1..1048576, got 0"},
      {cam + R"(, "render": {"k": 2.5}})", "/render/k: k must be an integer, got 2.5"},
      {cam + R"(, "render": {"photons": -1}})", "photons must be in 0..17179869184, got -1"},
      {cam + R"(, "render": {"gather": "ray"}})", "gather must be one of projection, rays, none"},
      {cam + R"(, "materials": {"g": {"type": "dielectric", "ior": 0.5}}})",
       "/materials/g/ior: ior must be in [1, 4], got 0.5"},
      {cam + R"(, "materials": {"l": {"type": "emissive", "radiance": [-1, 0, 0]}}})",
       "/materials/l/radiance/0: radiance[0] must be in [0, 1e+15], got -1"},
      {cam + R"(, "materials": {"l": {"type": "emissive", "radiance": [1e300, 0, 0]}}})",
       "/materials/l/radiance/0: radiance[0] must be in [0, 1e+15], got 1e+300"},
      {cam + R"(, "render": {"spp": 1e10}})", "/render/spp: spp must be in 1..1048576"},
      {cam + R"(, "render": {"samples": ""}})", "/render/samples: samples must not be empty"},
      {cam + R"(, "render": {"spp": "16"}})", "spp must be an integer, not a string"},
      {cam + R"(, "materials": {"l": {"type": "lambert"}}})",
       "type must be one of diffuse, emissive, mirror, dielectric"},
      {R"({"camera": {"position": [0, 0, 0], "look_at": [0, 0, 1], "fov": 180}})",
       "/camera/fov: fov must be in (0, 180), got 180"},
      {R"({"camera": {"position": [0, 0, 0], "look_at": [0, 0, 1], "resolution": [0, 5]}})",
       "/camera/resolution/0: resolution[0] must be in 1..16384, got 0"},
      {R"({"camera": {"position": [0, 0, 0], "look_at": [0, 0, 0]}})",
       "/camera/look_at: look_at must differ from position"},
      {R"({"camera": {"position": [0, 0, 0], "look_at": [0, 1, 0]}})",
       "/camera/up: up must not be zero or parallel"},
      {R"({"camera": {"position": [0, 0], "look_at": [0, 1, 0]}})",
       "/camera/position: position must be an array of 3 numbers"},
      {cam + mat + R"(, "shapes": [{"type": "quad", "material": "m",
          "vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 0]]}]})",
       "/shapes/0/vertices: vertices must have 4 elements, has 3"},
      {cam + mat + R"(, "shapes": [{"type": "triangle", "material": "m",
          "vertices": [[0, 0, 0], [1, 0, 0], [1, 1e999, 0]]}]})",
       "inline.json:2: /shapes/0/vertices/2/1: number overflows a double"},
      {cam + mat + R"(, "shapes": [{"type": "triangle", "material": "m",
          "vertices": [[0, 0, 0], [1, 0, 0], [1, 1e38, 0]], "transform": {"scale": 1e3}}]})",
       "/shapes/0: vertex coordinates overflow float"},
      {cam + mat + R"(, "shapes": [{"type": "box", "material": "m", "min": [0, 0, 0],
          "max": [1, 1, 1], "transform": {"scale": 0}}]})",
       "/shapes/0/transform/scale: scale must be non-zero"},
      {cam + mat + R"(, "shapes": [{"type": "sphere"}]})", "/shapes/0/type: type must be one of"},
      {cam + mat + R"(, "shapes": [{"type": "obj", "file": "no-material.obj"}]})",
       "/shapes/0/file: face 1 of 'no-material.obj' has no material in the file"},
      {cam + R"(, "shapes": {}})", "/shapes: shapes must be an array, not an object"},
      {"[1, 2]", "inline.json:1: scene must be an object, not an array"},
      {"", "inline.json:1: JSON syntax error"},
  };
  for (const Case& c : cases) {
    const std::string e = parseError(c.json);
    EXPECT_NE(e.find(c.expected), std::string::npos) << "got: " << e << "\nwant: " << c.expected;
  }
}

TEST(SceneLoaderErrors, MissingSceneFile) {
  const std::string e = loadError(kData + "no-such-scene.json");
  EXPECT_NE(e.find("no-such-scene.json: cannot open scene file"), std::string::npos) << e;
}

// ---- the checked reader on its own ---------------------------------------------

TEST(JsonReader, LinesOfNestedValues) {
  const JsonDocument doc("{\n \"a\": [\n  1,\n  {\"b/c\": \"x\"}\n ],\n \"d\": {}\n}", "t.json");
  EXPECT_EQ(doc.lineOf(""), 1);
  EXPECT_EQ(doc.lineOf("/a"), 2);
  EXPECT_EQ(doc.lineOf("/a/0"), 3);
  EXPECT_EQ(doc.lineOf("/a/1/b~1c"), 4);
  EXPECT_EQ(doc.lineOf("/d"), 6);
  EXPECT_EQ(doc.lineOf("/d/missing"), 6);  // falls back to the enclosing object
}

TEST(JsonReader, ClosestMatch) {
  EXPECT_EQ(closestMatch("albdo", {"albedo", "radiance", "type"}), "albedo");
  EXPECT_EQ(closestMatch("albeod", {"albedo", "type"}), "albedo");  // swapped neighbours
  EXPECT_EQ(closestMatch("colour", {"albedo", "type"}), "");
  EXPECT_EQ(closestMatch("x", {"k"}), "");
}

// ---- OBJ/MTL input that tinyobjloader reads as something else ----------------

// What loading a scene of one OBJ (and its MTL, if any) throws, written to a
// fresh folder; fails the test if it loads.
std::string objError(const std::string& name, const std::string& obj, const std::string& mtl = "") {
  const std::string dir = ::testing::TempDir() + "/obj-" + name + "/";
  std::system(("mkdir -p '" + dir + "'").c_str());
  std::ofstream(dir + name + ".obj") << (mtl.empty() ? "" : "mtllib " + name + ".mtl\n") << obj;
  if (!mtl.empty()) std::ofstream(dir + name + ".mtl") << mtl;
  std::ofstream(dir + "scene.json")
      << "{" << kCamera
      << R"(, "materials": {"grey": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
  "shapes": [{"type": "obj", "file": ")"
      << name << R"(.obj", "material": "grey"}]})";
  return loadError(dir + "scene.json");
}

const char* kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

// Loads a scene of one OBJ with the text `obj`, all of it grey, from a fresh folder.
Scene loadGreyObj(const std::string& name, const std::string& obj) {
  const std::string dir = ::testing::TempDir() + "/obj-" + name + "/";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + name + ".obj") << obj;
  std::ofstream(dir + "scene.json")
      << "{" << kCamera
      << R"(, "materials": {"grey": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
  "shapes": [{"type": "obj", "file": ")"
      << name << R"(.obj", "material": "grey"}]})";
  return loadScene(dir + "scene.json", renderSettingDescriptions());
}

TEST(SceneLoaderObjErrors, OverflowingFaceIndexIsRejected) {
  // (20 digits: tinyobjloader wraps it into some index, maybe in range.)
  const std::string e =
      objError("overflow", std::string(kTriangle) + "f 1 2 99999999999999999999\n");
  EXPECT_NE(e.find("overflow.obj:4: face 1: '99999999999999999999' has an index beyond 2147483647"),
            std::string::npos)
      << e;
  const std::string word = objError("word", std::string(kTriangle) + "f 1 2 x\n");
  EXPECT_NE(word.find("word.obj:4: face 1: 'x' is not a vertex reference"), std::string::npos)
      << word;
  const std::string zero = objError("zero", std::string(kTriangle) + "f 0 1 2\n");
  EXPECT_NE(zero.find("zero.obj:4: face 1: '0' has index 0"), std::string::npos) << zero;
  // v/t/n, v//n and relative indices stay valid.
  EXPECT_EQ(loadGreyObj("forms", std::string(kTriangle) + "vt 0 0\nvn 0 0 1\nf 1/1/1 2//1 -1\n")
                .triangleCount(),
            1u);
}

TEST(SceneLoaderObjErrors, MtlNumbersThatAreNotNumbersAreRejected) {
  const std::string obj = std::string(kTriangle) + "usemtl m\nf 1 2 3\n";
  const std::string nan = objError("ke-nan", obj, "newmtl m\nKd 0.5 0.5 0.5\nKe nan 1 1\n");
  EXPECT_NE(nan.find("ke-nan.mtl:3: material 'm': Ke has a non-finite number 'nan'"),
            std::string::npos)
      << nan;
  const std::string abc = objError("kd-abc", obj, "newmtl m\nKd abc def ghi\n");
  EXPECT_NE(abc.find("kd-abc.mtl:2: material 'm': Kd has a number 'abc' that is not a number"),
            std::string::npos)
      << abc;
  const std::string two = objError("kd-two", obj, "newmtl m\nKd 0.5 0.5\n");
  EXPECT_NE(two.find("kd-two.mtl:2: material 'm': Kd needs one or three numbers"),
            std::string::npos)
      << two;
}

// Issue 14: a NUL in a path cut it short ("tiny.obj\u0000x" loaded tiny.obj).
TEST(SceneLoaderErrors, NulInAStringIsRejected) {
  const std::string e = parseError(std::string("{") + kCamera +
                                   R"(, "shapes": [{"type": "obj", "file": "tiny.obj\u0000x"}]})");
  EXPECT_NE(e.find("/shapes/0/file: file must not contain a NUL character"), std::string::npos)
      << e;
}

TEST(SceneLoaderObjErrors, ObjWithoutFacesIsAnError) {
  const std::string none = objError("no-faces", kTriangle);
  EXPECT_NE(none.find("no-faces.obj: has no faces (mesh of"), std::string::npos) << none;
  const std::string garbage = objError("garbage", "this is not an OBJ file\n\x01\x02\x03\n");
  EXPECT_NE(garbage.find("garbage.obj: has no faces"), std::string::npos) << garbage;
}

// ---- issue 14: input that took unbounded memory, time or precision ----------

double secondsOf(const std::function<void()>& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// 10^5 levels took memory growing with the square of the depth (the line scan).
TEST(SceneLoaderLimits, DeepNestingIsRefusedBeforeParsing) {
  std::string e;
  const double seconds =
      secondsOf([&] { e = parseError(std::string(100000, '[') + std::string(100000, ']')); });
  EXPECT_NE(e.find("inline.json:1: JSON nested deeper than 64 levels"), std::string::npos) << e;
  EXPECT_LT(seconds, 1.0);
  // 64 levels are read (and are then no scene), brackets inside strings do not count.
  EXPECT_NE(parseError(std::string(64, '[') + std::string(64, ']'))
                .find("scene must be an object, not an array"),
            std::string::npos);
  EXPECT_NE(parseError("{\"camera\": \"" + std::string(100, '[') + "\"}")
                .find("camera must be an object"),
            std::string::npos);
}

// /dev/zero as the scene or as a mesh read until memory ran out.
TEST(SceneLoaderLimits, DevZeroAsSceneOrMeshFailsAtOnce) {
  std::string scene, mesh, named;
  // (As zero.obj too: without an extension the mesh is refused for that
  // first, before any read.)
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("gspm-devzero-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path link = dir / "zero.obj";
  std::filesystem::remove(link);
  std::filesystem::create_symlink("/dev/zero", link);
  const double seconds = secondsOf([&] {
    scene = loadError("/dev/zero");
    mesh = parseError(std::string("{") + kCamera +
                      R"(, "shapes": [{"type": "obj", "file": "/dev/zero", "material": "m"}],
                      "materials": {"m": {"type": "diffuse", "albedo": [1, 1, 1]}}})");
    named = parseError(std::string("{") + kCamera + R"(, "shapes": [{"type": "mesh", "file": ")" +
                       link.string() + R"(", "material": "m"}],
                      "materials": {"m": {"type": "diffuse", "albedo": [1, 1, 1]}}})");
  });
  std::filesystem::remove_all(dir);
  EXPECT_NE(mesh.find("/shapes/0/file: mesh file '/dev/zero' has extension ''"), std::string::npos)
      << mesh;
  mesh = named;
  EXPECT_NE(scene.find("/dev/zero: has a NUL byte: it is not text, so not a scene file"),
            std::string::npos)
      << scene;
  EXPECT_NE(mesh.find("zero.obj' has a NUL byte"), std::string::npos) << mesh;
  EXPECT_LT(seconds, 1.0);
}

TEST(SceneLoaderLimits, InputFilesAreReadUpToTheirCap) {
  const std::string path = ::testing::TempDir() + "/cap.txt";
  std::ofstream(path) << "0123456789";
  std::string text;
  EXPECT_EQ(readInputFile(path, 10, text), InputRead::Ok);
  EXPECT_EQ(text, "0123456789");
  EXPECT_EQ(readInputFile(path, 9, text), InputRead::TooLarge);
  EXPECT_EQ(text, "");
  EXPECT_EQ(readInputFile(::testing::TempDir(), 9, text), InputRead::IsDirectory);
  EXPECT_EQ(readInputFile(path + ".missing", 9, text), InputRead::CannotOpen);
  EXPECT_EQ(describeInputRead(InputRead::TooLarge, kMaxSceneFileBytes, "a scene file"),
            "is larger than 256 MiB, the limit for a scene file");
}

// "max_radius": 1e-400 read as 0, the automatic radius, without a word.
TEST(SceneLoaderErrors, NumberThatUnderflowsToZeroIsRejected) {
  const std::string cam = std::string("{") + kCamera;
  const std::string e = parseError(cam + R"(, "render": {"max_radius": 1e-400}})");
  EXPECT_NE(e.find("/render/max_radius: number 1e-400 underflows a double"), std::string::npos)
      << e;
  const std::string albedo = parseError(
      cam + R"(, "materials": {"m": {"type": "diffuse", "albedo": [0.5, -25E-1000, 1]}}})");
  EXPECT_NE(albedo.find("/materials/m/albedo/1: number -25E-1000 underflows"), std::string::npos)
      << albedo;
  // Zeros written any way are zeros; a subnormal reaches the range check.
  EXPECT_EQ(parseScene(cam + R"(, "render": {"max_radius": 0e-400}})", "t.json", kData,
                       renderSettingDescriptions())
                .settings.parts.get<PhotonRenderSettings>()
                .maxRadius,
            0.0f);
  EXPECT_NE(parseError(cam + R"(, "render": {"max_radius": 1e-310}})")
                .find("max_radius must be 0 (automatic) or in"),
            std::string::npos);
}

// Radiance 1e38 overflowed the light's power and the pixels to Inf.
TEST(SceneLoaderErrors, RadianceThatWouldOverflowIsRejected) {
  const std::string cam = std::string("{") + kCamera;
  const std::string e =
      parseError(cam + R"(, "materials": {"l": {"type": "emissive", "radiance": [1, 1e38, 1]}}})");
  EXPECT_NE(e.find("/materials/l/radiance/1: radiance[1] must be in [0, 1e+15], got 1e+38"),
            std::string::npos)
      << e;
  const std::string obj = std::string(kTriangle) + "usemtl m\nf 1 2 3\n";
  const std::string ke = objError("ke-big", obj, "newmtl m\nKe 1e38 1 1\n");
  EXPECT_NE(ke.find("ke-big.obj: MTL material 'm': Ke must be in [0, 1e+15], got "),
            std::string::npos)
      << ke;
}

// Found by tests/fuzz (regressions/obj/vw-joint-id-overflows-int.obj):
// tinyobjloader cast a skin-weight joint id of 1e39 to int, undefined behaviour.
TEST(SceneLoaderObjErrors, VertexWeightIdsMustBeIntegers) {
  const std::string e = objError("vw", std::string(kTriangle) + "vw 1 1e39 0.5\nf 1 2 3\n");
  EXPECT_NE(e.find("vw.obj:4: vertex weight line (vw) has an id '1e39' that is not an integer in "
                   "0..2147483647"),
            std::string::npos)
      << e;
  const std::string word = objError("vw-word", std::string(kTriangle) + "vw 1 0z5 0.5\nf 1 2 3\n");
  EXPECT_NE(
      word.find("vw-word.obj:4: vertex weight line (vw) has a number '0z5' that is not a number"),
      std::string::npos)
      << word;
  EXPECT_EQ(loadGreyObj("vw-ok", std::string(kTriangle) + "vw 1 0 0.25 2 0.75\nf 1 2 3\n")
                .triangleCount(),
            1u);
}

// An mtllib that is a directory said "has no MTL material".
TEST(SceneLoaderObjErrors, MtllibThatIsADirectoryIsNamed) {
  const std::string dir = ::testing::TempDir() + "/obj-mtldir/";
  std::filesystem::create_directories(dir + "d.mtl");
  std::ofstream(dir + "m.obj") << "mtllib d.mtl\n" << kTriangle << "usemtl x\nf 1 2 3\n";
  std::ofstream(dir + "scene.json")
      << "{" << kCamera << R"(, "shapes": [{"type": "obj", "file": "m.obj"}]})";
  const std::string e = loadError(dir + "scene.json");
  EXPECT_NE(e.find("m.obj: mtllib 'd.mtl' ("), std::string::npos) << e;
  EXPECT_NE(e.find("d.mtl) is a directory, not an MTL file"), std::string::npos) << e;
}

}  // namespace
}  // namespace gspm
