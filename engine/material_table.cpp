// The name table of material kinds: the scene file's "type" names, and the
// names the mesh loaders map MTL and glTF materials to. One line per kind;
// each is defined in engine/materials/<name>.cpp.
#include <stdexcept>

#include "engine/material.hpp"

namespace gspm {

const MaterialKind& emissiveMaterial();
const MaterialKind& mirrorMaterial();
const MaterialKind& dielectricMaterial();

const std::vector<const MaterialKind*>& materialKinds() {
  // One line per kind.
  // clang-format off
  static const std::vector<const MaterialKind*> kinds = {
      &diffuseMaterial(),
      &emissiveMaterial(),
      &mirrorMaterial(),
      &dielectricMaterial(),
  };
  // clang-format on
  return kinds;
}

const MaterialKind& materialKind(std::string_view name) {
  for (const MaterialKind* kind : materialKinds())
    if (kind->name == name) return *kind;
  throw std::invalid_argument("no material kind named '" + std::string(name) + "'");
}

}  // namespace gspm
