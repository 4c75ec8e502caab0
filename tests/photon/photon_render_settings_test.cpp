// The photon integrator's render settings (photon/photon_render_settings.cpp):
// the names of its indirect modes, and PhotonSettings resolving them (its
// list's keys and defaults: render_settings_table_test.cpp, with every part's).
#include "photon/photon_render_settings.hpp"

#include <gtest/gtest.h>

#include "photon/photon_settings.hpp"
#include "tests/support/test_scenes.hpp"

namespace gspm {
namespace {

TEST(PhotonRenderSettings, EnumNamesRoundTrip) {
  for (const IndirectMode m :
       {IndirectMode::Photons, IndirectMode::SingleBounce, IndirectMode::None})
    EXPECT_EQ(enumFromName<IndirectMode>(nameOf(m)), m);
  EXPECT_EQ(enumFromName<IndirectMode>("single-bounce"), IndirectMode::SingleBounce);
}

TEST(PhotonRenderSettings, PhotonSettingsReadThePhotonPart) {
  RenderSettings rs;
  rs.seed = 11;
  PhotonRenderSettings& p = rs.parts.get<PhotonRenderSettings>();
  p.photons = 1234;
  p.causticPhotons = 56;
  p.k = 7;
  const Scene scene = test::cornellRoom(false);
  const PhotonSettings s = PhotonSettings::fromRender(rs, scene);
  EXPECT_EQ(s.globalPhotons, 1234);
  EXPECT_EQ(s.causticPhotons, 56);
  EXPECT_EQ(s.k, 7);
  EXPECT_EQ(s.seed, 11u);
  EXPECT_EQ(s.maxRadius, PhotonSettings::defaultMaxRadius(scene));  // max_radius 0: automatic
}

}  // namespace
}  // namespace gspm
