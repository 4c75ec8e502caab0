// The checks of output paths that every command makes before any work, so a
// bad path fails at once with the flag's name rather than after the render.
#pragma once

#include <string>

namespace gspm::app {

// An image output (render -o, compare -o): it must end in .exr or .png (both
// are written, from the name without its extension) and its directory must exist.
void checkImageOutput(const std::string& path, const std::string& flag);
// Any other output (--stats, --json): its directory must exist.
void checkOutputDirectory(const std::string& path, const std::string& flag);

}  // namespace gspm::app
