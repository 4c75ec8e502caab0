// Load time of a 1M-triangle mesh (a UV sphere, generated here: nothing
// large is committed) as binary PLY, ASCII PLY, glTF (.glb) and OBJ, each
// with per-vertex normals: the loader alone, and the whole scene load
// (transforms, Scene::finalize). docs/scene-format.md quotes the numbers.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "engine/mesh_file.hpp"
#include "engine/scene_loader.hpp"
#include "tests/support/mesh_files.hpp"

namespace gspm {
namespace {

namespace fs = std::filesystem;

// 500 x 1000 quads: 1,000,000 triangles, 501,000 vertices.
const fs::path& meshFolder() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("gspm-mesh-load-" + std::to_string(::getpid()));
    fs::create_directories(d);
    const test::IndexedMesh sphere = test::makeSphere(500, 1000);
    test::writePly((d / "sphere.ply").string(), sphere, true);
    test::writePly((d / "sphere-ascii.ply").string(), sphere, false);
    test::GltfOptions glb;
    glb.binary = true;
    test::writeGltf((d / "sphere.glb").string(), sphere, glb);
    test::writeObj((d / "sphere.obj").string(), sphere);
    return d;
  }();
  return dir;
}

void loadFile(benchmark::State& state, const char* file) {
  const std::string path = (meshFolder() / file).string();
  size_t triangles = 0;
  for (auto _ : state) triangles = loadMeshFile(path, {"bench", "", 0}).faces.size();
  state.counters["triangles"] = double(triangles);
  state.counters["MB"] = double(fs::file_size(path)) / 1e6;
}

void loadScene(benchmark::State& state, const char* file) {
  const std::string scene = std::string(R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
      "materials": {"w": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
      "shapes": [{"type": "mesh", "file": ")") +
                            file + R"(", "material": "w"}]})";
  size_t triangles = 0;
  for (auto _ : state)
    triangles = parseScene(scene, "bench.json", meshFolder().string(), engineSettingDescriptions())
                    .triangleCount();
  state.counters["triangles"] = double(triangles);
}

BENCHMARK_CAPTURE(loadFile, binary_ply, "sphere.ply")->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(loadFile, ascii_ply, "sphere-ascii.ply")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(loadFile, glb, "sphere.glb")->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(loadFile, obj, "sphere.obj")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(loadScene, binary_ply, "sphere.ply")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(loadScene, obj, "sphere.obj")->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace gspm

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  std::filesystem::remove_all(gspm::meshFolder());
  return 0;
}
