// The checks of output paths that every command makes before any work, so a
// bad path fails at once with the flag's name rather than after the render.
#pragma once

#include <string>
#include <vector>

namespace gspm::app {

// An image output (render -o, compare -o): it must end in .exr or .png, and
// both files (the name with .exr and with .png) must be writable as below.
void checkImageOutput(const std::string& path, const std::string& flag);
// Only the first part: the name ends in .exr or .png.
void checkImageExtension(const std::string& path, const std::string& flag);
// Any output file (--stats, --json): its directory exists, it is no
// directory, and a file can be created there under its name and its
// temporary's (whyNotWritable: a read-only folder, /proc, a name too long).
void checkOutputFile(const std::string& path, const std::string& flag);

// A file the command reads or writes, and what it is ("the scene",
// "--stats"), for the check below.
struct NamedPath {
  std::string path, what;
};
// An output must be none of these files (inputs, and the other outputs):
// `--stats` naming the scene would overwrite it without a word.
void checkNotOverwriting(const std::string& path, const std::string& flag,
                         const std::vector<NamedPath>& others);
// The two files an image output writes: FILE.exr and FILE.png.
std::vector<std::string> imageOutputFiles(const std::string& path);

}  // namespace gspm::app
