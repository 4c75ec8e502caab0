// The gather's render settings (gather/gather_settings.cpp): its rows set
// its part, and the names of its methods (its list's keys and defaults:
// tests/photon/render_settings_table_test.cpp, with every part's).
#include "gather/gather_settings.hpp"

#include <gtest/gtest.h>

namespace gspm {
namespace {

TEST(GatherSettings, TheRowsSetTheGathersPart) {
  RenderSettings s;
  for (const SettingDescription& d : gatherSettingDescriptions()) {
    if (d.key == "gather") d.set(s, std::string("rays"));
    if (d.key == "samples") d.set(s, std::string("geodesic:2113"));
  }
  EXPECT_EQ(s.parts.get<GatherSettings>().method, GatherMethod::Rays);
  EXPECT_EQ(s.parts.get<GatherSettings>().samples, "geodesic:2113");
}

TEST(GatherSettings, EnumNamesRoundTrip) {
  for (const GatherMethod g : {GatherMethod::Projection, GatherMethod::Rays, GatherMethod::None})
    EXPECT_EQ(enumFromName<GatherMethod>(nameOf(g)), g);
  EXPECT_EQ(enumFromName<GatherMethod>("bogus"), std::nullopt);
}

}  // namespace
}  // namespace gspm
