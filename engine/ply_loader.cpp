// PLY: the checks Assimp does not make, then Assimp.
#include "engine/ply_loader.hpp"

#include <assimp/scene.h>

#include <fstream>
#include <sstream>

#include "engine/assimp_mesh.hpp"
#include "engine/error.hpp"

namespace gspm {

namespace {

struct PlyHeader {
  bool ascii = false;
  uint64_t elements = 0;  // vertices, faces and any other element, summed
  std::vector<std::string> ignoredProperties;
  size_t headerBytes = 0;
};

// The header up to end_header. Assimp checks it too, but says less about what
// is wrong, and reads an ASCII file shorter than its header as if the rest
// were zeros.
PlyHeader readHeader(std::istream& in, const std::string& path) {
  PlyHeader h;
  std::string line, element;
  if (!std::getline(in, line) || (line != "ply" && line != "ply\r"))
    throw InputError(path, "", "is not a PLY file (the first line is not 'ply')");
  h.headerBytes = line.size() + 1;
  int lineNo = 1;
  while (std::getline(in, line)) {
    ++lineNo;
    h.headerBytes += line.size() + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "end_header") return h;
    if (key == "format") {
      std::string format;
      words >> format;
      h.ascii = format == "ascii";
    } else if (key == "element") {
      uint64_t count = 0;
      words >> element;
      if (!(words >> count))
        throw InputError(path, "", "element '" + element + "' has no count", lineNo);
      h.elements += count;
    } else if (key == "property") {
      std::string type, name;
      words >> type;
      if (type == "list") words >> type >> type;  // count type, item type
      words >> name;
      // Assimp's names for texture coordinates too (for a textured "material").
      const bool uv = name == "s" || name == "t" || name == "u" || name == "v" ||
                      name == "texture_u" || name == "texture_v";
      const bool read =
          (element == "vertex" && (name == "x" || name == "y" || name == "z" || name == "nx" ||
                                   name == "ny" || name == "nz" || uv)) ||
          (element == "face" && (name == "vertex_indices" || name == "vertex_index"));
      if (!read) h.ignoredProperties.push_back(element + "." + name);
    }
  }
  throw InputError(path, "", "PLY header has no end_header line");
}

// The number of data lines after the header: in ASCII PLY one a element.
uint64_t dataLines(std::istream& in) {
  uint64_t n = 0;
  std::string line;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) ++n;
  return n;
}

}  // namespace

TriangleMesh loadPly(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open PLY file");
  const PlyHeader header = readHeader(in, path);
  if (header.ascii) {
    const uint64_t lines = dataLines(in);
    if (lines < header.elements)
      throw InputError(path, "",
                       "PLY data has " + std::to_string(lines) + " lines, the header declares " +
                           std::to_string(header.elements) + " elements (the file is cut short?)");
  }
  TriangleMesh mesh = importWithAssimp(path, "PLY", nullptr);
  if (!header.ignoredProperties.empty()) {
    std::string list;
    for (const std::string& p : header.ignoredProperties) list += (list.empty() ? "" : ", ") + p;
    mesh.warnings.push_back("PLY properties ignored: " + list);
  }
  return mesh;
}

}  // namespace gspm
