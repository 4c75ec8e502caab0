// Fuzz target: scene file text through parseScene. Every input must load or
// throw InputError (one line for the user); any other exception, a crash, a
// leak or an input slower than the run's -timeout is a finding. Meshes are
// looked up in tests/fuzz/meshes/.
#include <cstdint>
#include <string>

#include "engine/error.hpp"
#include "engine/scene_loader.hpp"
#include "photon/render_settings_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    gspm::parseScene(text, "fuzz.json", GSPM_FUZZ_DIR "/meshes", gspm::renderSettingDescriptions());
  } catch (const gspm::InputError&) {
  }
  return 0;
}
