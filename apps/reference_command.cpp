// gspm reference: the converged path-traced image of a scene, from the cache
// or rendered into it (verify/reference_cache.hpp); -o copies it out.
#include <cstdio>
#include <filesystem>

#include "apps/command.hpp"
#include "apps/output_checks.hpp"
#include "apps/scene_flags.hpp"
#include "engine/error.hpp"
#include "engine/image_io.hpp"
#include "verify/reference_cache.hpp"

namespace gspm::app {

namespace {

struct ReferenceArgs {
  std::string scene;
  std::string output;
  std::optional<std::string> resolution;
  ReferenceSettings settings;
  int threads = 0;
  bool quiet = false;
};

int runReference(ReferenceArgs& a) {
  // Every check before the render, so bad input costs nothing and writes nothing.
  if (!a.output.empty()) {
    if (std::filesystem::path(a.output).extension() != ".exr")
      throw InputError("-o", "", "output must end in .exr, got '" + a.output + "'");
    checkOutputFile(a.output, "-o");
  }
  if (a.resolution) std::tie(a.settings.width, a.settings.height) = parseResolution(*a.resolution);
  const int threads = effectiveThreads(a.threads);
  ReferenceOptions options;
  options.quiet = a.quiet;
  const Reference ref = loadOrRenderReference(a.scene, a.settings, threads, options);
  if (!a.output.empty())
    writeAtomically(a.output, [&](const std::string& tmp) {
      std::filesystem::copy_file(ref.path, tmp, std::filesystem::copy_options::overwrite_existing);
    });
  // stdout, not the log: what a script reads back.
  std::printf("%s %s (%dx%d, %d spp, %.2f s)\n", ref.cached ? "cached" : "rendered",
              ref.path.c_str(), ref.image.width, ref.image.height, a.settings.spp, ref.seconds);
  if (!a.output.empty()) std::printf("copied to %s\n", a.output.c_str());
  return 0;
}

}  // namespace

Command addReferenceCommand(CLI::App& app) {
  auto args = std::make_shared<ReferenceArgs>();
  CLI::App* cmd = app.add_subcommand(
      "reference",
      "the converged path-traced image of a scene, rendered once and then read from the cache "
      "($GSPM_CACHE_DIR, else $XDG_CACHE_HOME/gspm/references, else ~/.cache/gspm/references), "
      "keyed by the contents of the scene file and its meshes and by spp, resolution, seed and "
      "max depth");
  cmd->add_option("scene", args->scene, "scene file (JSON), e.g. scenes/cornell-box.json")
      ->required()
      ->check(CLI::ExistingFile);
  addSettingOption(
      *cmd, "spp", args->settings.spp,
      "default " + std::to_string(kDefaultReferenceSpp) + "; the scene's render.spp is not used");
  addResolutionOption(*cmd, args->resolution);
  addSettingOption(*cmd, "seed", args->settings.seed,
                   "default 0; the scene's render.seed is not used");
  addThreadsOption(*cmd, args->threads, "not part of the key: any count gives the same image");
  cmd->add_option("-o,--output", args->output,
                  "also copy the reference to FILE.exr (its metadata says what it is of)");
  addQuietFlag(*cmd, args->quiet);
  return {cmd, [args] { return runReference(*args); }};
}

}  // namespace gspm::app
