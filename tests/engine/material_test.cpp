// Materials behind one interface (engine/material.hpp): the name table that
// every loader looks kinds up in, the flags the renderers ask, and the
// BSDFs' samples in both transport modes.
#include "engine/material.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "engine/bsdf.hpp"
#include "engine/error.hpp"
#include "engine/scene_loader.hpp"

namespace gspm {
namespace {

TEST(MaterialTable, EveryNameOnceAndFoundByName) {
  std::set<std::string_view> names;
  for (const MaterialKind* kind : materialKinds()) {
    EXPECT_TRUE(names.insert(kind->name).second) << kind->name;
    EXPECT_EQ(&materialKind(kind->name), kind);
  }
  EXPECT_THROW(materialKind("velvet"), std::invalid_argument);
  EXPECT_EQ(Material{}.kind, &diffuseMaterial());
}

TEST(MaterialTable, FlagsSayWhatTheRenderersAsk) {
  EXPECT_TRUE(materialKind("diffuse").bsdf.flags() == BsdfFlags::Diffuse);
  EXPECT_TRUE(materialKind("emissive").bsdf.flags() == BsdfFlags::Diffuse);
  EXPECT_TRUE(materialKind("mirror").bsdf.flags() == BsdfFlags::SpecularReflection);
  EXPECT_TRUE(materialKind("dielectric").bsdf.flags() ==
              (BsdfFlags::SpecularReflection | BsdfFlags::SpecularTransmission));
  Material glass;
  glass.kind = &materialKind("dielectric");
  EXPECT_TRUE(glass.isSpecular());
  EXPECT_FALSE(glass.isDiffuse());
  Material lamp;
  lamp.kind = &materialKind("emissive");
  EXPECT_FALSE(lamp.isEmissive());  // no radiance, no light
  lamp.radiance = Color(1.0f);
  EXPECT_TRUE(lamp.isEmissive());
  EXPECT_TRUE(lamp.isDiffuse());
}

// The scene file's "type" is checked against the table, in its order.
TEST(MaterialTable, SceneFileTypesAreTheTable) {
  std::string list;
  for (const MaterialKind* kind : materialKinds())
    list += (list.empty() ? "" : ", ") + std::string(kind->name);
  try {
    parseScene(R"({"camera": {"position": [0, 1, 5], "look_at": [0, 1, 0]},
        "materials": {"m": {"type": "velvet"}}})",
               "inline.json", GSPM_SOURCE_DIR, engineSettingDescriptions());
    FAIL() << "velvet loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("type must be one of " + list + ", got 'velvet'"),
              std::string::npos)
        << e.what();
  }
}

// Photons (TransportMode::Importance) leave a diffuse surface about its face
// normal whatever the shading normal, with the albedo as weight; camera paths
// follow the shading normal.
TEST(Bsdf, DiffuseSampleInBothModes) {
  Material grey;
  grey.albedo = Color(0.5f);
  SurfaceHit s;
  s.n = Vec3(0.0f, 0.0f, 1.0f);
  s.wo = Vec3(0.0f, 0.0f, 1.0f);
  s.material = &grey;
  Rng rng(3, RngDomain::Test, 0);
  for (int i = 0; i < 1000; ++i) {
    const BsdfSample photon = sampleBsdf(s, rng, TransportMode::Importance);
    ASSERT_TRUE(photon.valid);
    EXPECT_GE(photon.wi.z, 0.0f);
    EXPECT_EQ(photon.weight, Color(0.5f));
    const BsdfSample camera = sampleBsdf(s, rng);
    if (camera.valid) {
      EXPECT_GT(camera.wi.z, 0.0f);
    }
  }
  EXPECT_EQ(diffuseBrdf(s), Color(0.5f) * kInvPi);
  Material mirror;
  mirror.kind = &materialKind("mirror");
  s.material = &mirror;
  EXPECT_EQ(diffuseBrdf(s), Color(0.0f));
}

}  // namespace
}  // namespace gspm
