// The checks every part's list of setting descriptions passes (the engine's,
// the gather's, the photon integrator's and the composed table): each key
// once, a non-empty help, and the default's text parses back, in range, to
// the default.
#pragma once

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "engine/render_settings.hpp"

namespace gspm::test {

inline void expectWellFormed(const SettingDescriptions& list, const std::string& owner = "") {
  const RenderSettings defaults;
  std::set<std::string> keys;
  for (const SettingDescription& d : list) {
    EXPECT_TRUE(keys.insert(d.key).second) << d.key;
    if (!owner.empty()) {
      EXPECT_EQ(d.owner, owner) << d.key;
    }
    SettingValue v;
    const std::string text = d.text(d.get(defaults));
    EXPECT_EQ(d.parse(text, v), "") << d.key << " default " << text;
    EXPECT_EQ(v, d.get(defaults)) << d.key;
    EXPECT_FALSE(d.help.empty()) << d.key;
  }
}

}  // namespace gspm::test
