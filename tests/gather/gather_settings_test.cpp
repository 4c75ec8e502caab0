// The gather's render settings (gather/gather_settings.cpp): its descriptions
// and the names of its methods.
#include "gather/gather_settings.hpp"

#include <gtest/gtest.h>

#include "tests/support/setting_descriptions.hpp"

namespace gspm {
namespace {

TEST(GatherSettings, EveryKeyOnceAndItsDefaultWithinItsRange) {
  test::expectWellFormed(gatherSettingDescriptions(), "gather");
  EXPECT_EQ(gatherSettingDescriptions().size(), 2u);
}

TEST(GatherSettings, TheRowsSetTheGathersPart) {
  RenderSettings s;
  for (const SettingDescription& d : gatherSettingDescriptions()) {
    if (d.key == "gather") d.set(s, std::string("rays"));
    if (d.key == "samples") d.set(s, std::string("geodesic:2113"));
  }
  EXPECT_EQ(GatherSettings::of(s).method, GatherMethod::Rays);
  EXPECT_EQ(GatherSettings::of(s).samples, "geodesic:2113");
}

TEST(GatherSettings, EnumNamesRoundTrip) {
  for (const GatherMethod g : {GatherMethod::Projection, GatherMethod::Rays, GatherMethod::None})
    EXPECT_EQ(enumFromName<GatherMethod>(nameOf(g)), g);
  EXPECT_EQ(enumFromName<GatherMethod>("bogus"), std::nullopt);
}

}  // namespace
}  // namespace gspm
