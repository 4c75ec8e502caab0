// Reading a whole input file (a scene, an OBJ, an MTL) with a size cap, so a
// device such as /dev/zero or a runaway file fails at once with a clear
// error instead of filling memory.
#pragma once

#include <cstdint>
#include <string>

namespace gspm {

// The caps, far above any real input (the 1M-triangle scale scene's OBJ is
// about 60 MB) and far below what would exhaust memory once parsed.
inline constexpr uint64_t kMaxSceneFileBytes = uint64_t(256) << 20;    // 256 MiB
inline constexpr uint64_t kMaxMeshFileBytes = uint64_t(1) << 30;       // 1 GiB, OBJ
inline constexpr uint64_t kMaxMaterialFileBytes = uint64_t(64) << 20;  // 64 MiB, MTL

// Binary: a NUL byte, which no scene, OBJ or MTL text has (and /dev/zero
// has at once, so it fails on its first bytes rather than at the cap).
enum class InputRead { Ok, CannotOpen, IsDirectory, TooLarge, Binary };

// Reads `path` into `text`, at most `maxBytes` of it (more is TooLarge).
InputRead readInputFile(const std::string& path, uint64_t maxBytes, std::string& text);

// "is a directory, not a scene file", "is larger than 256 MiB, the limit for a scene file"
std::string describeInputRead(InputRead result, uint64_t maxBytes, const std::string& what);

}  // namespace gspm
