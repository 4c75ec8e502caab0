// glTF 2.0: what Assimp says too little about checked first, then Assimp,
// then the materials.
#include "engine/gltf_loader.hpp"

#include <assimp/GltfMaterial.h>
#include <assimp/material.h>
#include <assimp/scene.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/assimp_mesh.hpp"
#include "engine/error.hpp"

namespace gspm {

namespace {

// The glTF's JSON (a .gltf's text, a .glb's JSON chunk), checked for glTF
// 2.0: Assimp would read glTF 1.0 too, says only "no suitable reader" for
// broken JSON, and names the default material it adds no differently from
// an unnamed one of the file's.
nlohmann::json readGltfJson(const std::string& path, bool binary) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open glTF file");
  std::string text;
  if (binary) {
    uint32_t header[5] = {};  // magic, version, length; JSON chunk length, type
    in.read(reinterpret_cast<char*>(header), 8);
    if (!in || std::memcmp(header, "glTF", 4) != 0)
      throw InputError(path, "", "is not a binary glTF (it does not start with 'glTF')");
    if (header[1] != 2)
      throw InputError(
          path, "",
          "is a version " + std::to_string(header[1]) + " binary glTF; gspm reads glTF 2.0");
    in.read(reinterpret_cast<char*>(header + 2), 12);
    if (!in || header[4] != 0x4E4F534Au)  // "JSON"
      throw InputError(path, "", "binary glTF whose first chunk is not JSON");
    text.resize(header[3]);
    in.read(text.data(), std::streamsize(text.size()));
    if (!in) throw InputError(path, "", "binary glTF cut short in its JSON chunk");
  } else {
    std::stringstream all;
    all << in.rdbuf();
    text = all.str();
  }
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path, "",
                     std::string("is not glTF: its JSON does not parse (") + e.what() + ")");
  }
  const auto asset = json.is_object() ? json.find("asset") : json.end();
  const bool two = asset != json.end() && asset->is_object() && asset->contains("version") &&
                   (*asset)["version"].is_string() &&
                   (*asset)["version"].get<std::string>().rfind("2.", 0) == 0;
  if (!two)
    throw InputError(path, "", "has no \"asset\": {\"version\": \"2.x\"}; gspm reads glTF 2.0");
  return json;
}

bool isBlack(const aiColor3D& c) {
  return c.r == 0.0f && c.g == 0.0f && c.b == 0.0f;
}

// One material, as the header says.
int convertMaterial(const std::string& path, const aiMaterial& in, unsigned index,
                    size_t fileMaterials, TriangleMesh& mesh) {
  // Assimp adds its default material after the file's, for primitives without one.
  if (index >= fileMaterials) return -1;
  aiString aiName;
  in.Get(AI_MATKEY_NAME, aiName);
  std::string name = aiName.C_Str();
  if (name.empty()) name = "material" + std::to_string(index);

  Material m;
  m.name = name;
  aiColor4D base(1.0f, 1.0f, 1.0f, 1.0f);
  if (in.Get(AI_MATKEY_BASE_COLOR, base) != AI_SUCCESS) in.Get(AI_MATKEY_COLOR_DIFFUSE, base);
  for (const float c : {base.r, base.g, base.b})
    if (!(c >= 0.0f && c <= 1.0f))
      throw InputError(path, "",
                       "material '" + name + "': baseColorFactor must be in [0, 1], got " +
                           formatNumber(double(c)));
  m.albedo = Color(base.r, base.g, base.b);
  aiColor3D emissive(0.0f, 0.0f, 0.0f);
  in.Get(AI_MATKEY_COLOR_EMISSIVE, emissive);
  for (const float c : {emissive.r, emissive.g, emissive.b})
    if (!(c >= 0.0f && std::isfinite(c)))
      throw InputError(
          path, "",
          "material '" + name + "': emissiveFactor must be >= 0, got " + formatNumber(double(c)));
  if (!isBlack(emissive)) {
    m.kind = &materialKind("emissive");
    m.radiance = Color(emissive.r, emissive.g, emissive.b);
  }

  std::vector<std::string> ignored;
  std::string texture;
  aiString texturePath;
  if (in.GetTexture(aiTextureType_BASE_COLOR, 0, &texturePath) == AI_SUCCESS ||
      in.GetTexture(aiTextureType_DIFFUSE, 0, &texturePath) == AI_SUCCESS) {
    const std::string uri = texturePath.C_Str();
    if (uri.empty() || uri[0] == '*')  // inside the .glb or a data: URI
      ignored.push_back("embedded baseColorTexture");
    else
      texture = (std::filesystem::path(path).parent_path() / uri).lexically_normal().string();
    m.textureScale = m.albedo;  // glTF multiplies the texture by the factor
  }
  float metallic = 0.0f;
  if (in.Get(AI_MATKEY_METALLIC_FACTOR, metallic) == AI_SUCCESS && metallic > 0.0f)
    ignored.push_back("metallicFactor " + formatNumber(double(metallic)));
  if (base.a < 1.0f) ignored.push_back("alpha " + formatNumber(double(base.a)));
  const std::pair<aiTextureType, const char*> textures[] = {
      {aiTextureType_NORMALS, "normalTexture"},
      {aiTextureType_EMISSIVE, "emissiveTexture"},
      {aiTextureType_UNKNOWN, "metallicRoughnessTexture"},
      {aiTextureType_LIGHTMAP, "occlusionTexture"}};
  for (const auto& [type, what] : textures)
    if (in.GetTextureCount(type) > 0) ignored.push_back(what);
  if (!ignored.empty()) {
    std::string list;
    for (const std::string& s : ignored) list += (list.empty() ? "" : ", ") + s;
    mesh.warnings.push_back("material '" + name + "': ignored " + list +
                            " (read as a diffuse surface of albedo baseColorFactor)");
  }
  mesh.materials.push_back(m);
  mesh.materialTextures.push_back(texture);
  return int(mesh.materials.size()) - 1;
}

}  // namespace

TriangleMesh loadGltf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  const nlohmann::json json = readGltfJson(path, ext == ".glb");
  const auto materials = json.find("materials");
  const size_t fileMaterials =
      materials != json.end() && materials->is_array() ? materials->size() : 0;
  return importWithAssimp(path, "glTF",
                          [&](const aiMaterial& material, unsigned index, TriangleMesh& mesh) {
                            return convertMaterial(path, material, index, fileMaterials, mesh);
                          });
}

}  // namespace gspm
