// gspm render: load a scene, run the integrator's passes, render the image,
// write EXR + PNG (+ stats JSON) atomically, checking that they can be
// written before the work. Ctrl-C or SIGTERM during the render keeps the
// finished tiles.
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <sstream>

#include "apps/command.hpp"
#include "apps/integrators.hpp"
#include "apps/interrupt.hpp"
#include "apps/output_checks.hpp"
#include "apps/scene_flags.hpp"
#include "engine/error.hpp"
#include "engine/image_io.hpp"
#include "engine/renderer.hpp"
#include "gather/cpu_isa.hpp"
#include "photon/render_settings_table.hpp"
#include "verify/emitter_mask.hpp"
#include "verify/image_metrics.hpp"

namespace gspm::app {

namespace {

struct RenderArgs {
  std::string scene;
  std::string output;
  std::string statsPath;
  std::string reference;
  SceneFlags flags;
};

std::string defaultOutput(const std::string& scenePath) {
  return "out/" + std::filesystem::path(scenePath).stem().string() + ".exr";
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

int runRender(RenderArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  // Ctrl-C or SIGTERM before the render ends gspm at once (nothing written
  // yet); during the render and the write it keeps the finished tiles.
  InterruptGuard interrupt("before the render");
  RenderStats stats;
  Scene scene = [&] {
    StageTimer t(stats, "load");
    return loadSceneWithFlags(a.scene, a.flags);
  }();
  const auto [width, height] = imageSize(scene, a.flags);
  if (a.output.empty()) {
    a.output = defaultOutput(a.scene);
    std::error_code ec;
    const auto dir = std::filesystem::path(a.output).parent_path();
    std::filesystem::create_directories(dir, ec);
    if (ec)
      throw InputError("-o", "",
                       "cannot create '" + dir.string() + "' for the default output " + a.output +
                           ": " + ec.message());
  }
  // Every output writable before any work, so none fails after the render.
  checkImageOutput(a.output, "-o");
  if (!a.statsPath.empty()) checkOutputFile(a.statsPath, "--stats");
  // No output may be an input, or another output.
  std::vector<NamedPath> inputs = {{a.scene, "the scene"}, {a.reference, "the --reference image"}};
  for (const std::string& mesh : scene.meshFiles)
    inputs.push_back({mesh, "a file the scene loads"});
  const std::vector<std::string> images = imageOutputFiles(a.output);
  for (const std::string& image : images) checkNotOverwriting(image, "-o", inputs);
  if (!a.statsPath.empty()) {
    std::vector<NamedPath> others = inputs;
    for (const std::string& image : images) others.push_back({image, "an image -o writes"});
    checkNotOverwriting(a.statsPath, "--stats", others);
  }
  // Read the reference before rendering: a bad one fails fast, not after the work.
  std::optional<Image> reference;
  if (!a.reference.empty()) {
    try {
      // The size from the header first: decoding a large image only to
      // refuse its size would take memory and time for nothing.
      const auto [refWidth, refHeight] = readImageSize(a.reference);
      if (refWidth != width || refHeight != height)
        throw InputError("--reference", "",
                         a.reference + " is " + std::to_string(refWidth) + "x" +
                             std::to_string(refHeight) + ", the render is " +
                             std::to_string(width) + "x" + std::to_string(height));
      reference = readImage(a.reference);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw InputError("--reference", "", e.what());
    }
    checkFinite(*reference, a.reference);
  }
  const bool log = !a.flags.quiet;
  if (!scene.hasEmitters())
    std::fprintf(stderr,
                 "gspm: warning: %s has no light (no emissive material): the image is black\n",
                 a.scene.c_str());

  const int threads = effectiveThreads(a.flags.threads);
  std::unique_ptr<EmbreeScene> embree;
  {
    StageTimer t(stats, "bvh");
    embree = std::make_unique<EmbreeScene>(scene, threads);
  }
  LightSampler lights(scene);
  auto integrator = makeIntegrator(scene, *embree, lights, a.flags.quiet);
  {
    StageTimer t(stats, "prepare");
    runWithThreads(threads, [&] { integrator->prepare(stats); });
  }

  RenderOptions opt = renderOptionsFrom(scene.settings);
  opt.threads = threads;
  opt.quiet = a.flags.quiet;
  opt.cancel = interrupt.flag();
  interrupt.keepResults();
  if (!a.flags.quiet)
    std::fprintf(stderr, "gspm: rendering %dx%d, %d spp (Ctrl-C writes the finished tiles)\n",
                 width, height, opt.spp);
  RenderResult result;
  {
    StageTimer t(stats, "render");
    result = renderImage(Camera(scene, width, height), *integrator, opt);
  }
  integrator->report(stats);
  if (log) std::fprintf(stderr, "gspm: writing %s\n", a.output.c_str());

  ImageMetadata meta = {{"scene", a.scene},
                        {"integrator", integrator->name()},
                        {"spp", std::to_string(opt.spp)},
                        {"sampler", nameOf(opt.sampler)},
                        {"gathers_per_pixel", std::to_string(effectiveGathersPerPixel(opt))},
                        {"seed", std::to_string(opt.seed)},
                        {"threads", std::to_string(threads)},
                        {"resolution", std::to_string(width) + "x" + std::to_string(height)},
                        {"render_time_s", fixed(stats.time("render"), 3)},
                        {"complete", result.cancelled ? "no" : "yes"}};
  // Scored as gspm diff --scene scores (verify/image_metrics.hpp).
  std::optional<ImageMetrics> error;
  if (reference) {
    const PixelMask seesLight = emitterMask(scene, *embree, width, height);
    error = measureError(result.image, *reference, &seesLight, {"the render", a.reference});
  }
  stats.addTime("total",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  std::string statsText;
  if (!a.statsPath.empty()) {
    nlohmann::json j = stats.toJson();
    j["scene"] = a.scene;
    j["integrator"] = integrator->name();
    j["resolution"] = {width, height};
    // world = origin + scale * the coordinates the renderer works in
    j["frame"] = {{"origin", {scene.frame.origin.x, scene.frame.origin.y, scene.frame.origin.z}},
                  {"scale", scene.frame.scale}};
    j["spp"] = opt.spp;
    j["sampler"] = nameOf(opt.sampler);
    j["gathers_per_pixel"] = effectiveGathersPerPixel(opt);
    j["direct_light"] = nameOf(scene.settings.directLight);
    j["threads"] = threads;
    j["isa"] = isaName(activeIsa());  // of the gather's and the lookup's kernels
    j["seed"] = opt.seed;
    j["settings"] = renderSettingsJson(scene.settings);  // every render setting as it ran
    j["complete"] = !result.cancelled;
    j["tiles"] = {{"done", result.tilesDone}, {"total", result.tilesTotal}};
    if (error) {
      j["error"] = toJson(*error);
      j["error"]["reference"] = a.reference;
    }
    statsText = j.dump(2) + "\n";
  }
  // EXR, PNG and stats in one batch: all are replaced, or (a full disk) none.
  std::vector<FileContent> alongside;
  if (!a.statsPath.empty()) alongside.push_back({a.statsPath, statsText});
  const std::pair<std::string, std::string> written =
      writeExrAndPng(a.output, result.image, meta, alongside);
  if (log && error)
    std::fprintf(stderr,
                 "gspm: against %s: rmse %.4g (%.4g without the %zu pixels that see a light), "
                 "relative mse %.4g, mean absolute error %.4g, mean relative difference %.4g\n",
                 a.reference.c_str(), error->full.rmse, error->masked.rmse, error->maskedOutPixels,
                 error->full.relMse, error->full.mae, error->full.meanRelDiff);
  if (log)
    std::fprintf(stderr, "gspm: wrote %s and %s (%dx%d, %d spp, %.2f s)\n", written.first.c_str(),
                 written.second.c_str(), width, height, opt.spp, stats.time("total"));
  if (result.cancelled) {
    std::fprintf(stderr, "gspm: interrupted: %d of %d tiles finished; the rest are black\n",
                 result.tilesDone, result.tilesTotal);
    return interrupt.exitCode();
  }
  if (interrupt.signal() != 0) {
    std::fprintf(stderr, "gspm: interrupted after the render: its files were written in full\n");
    return interrupt.exitCode();
  }
  return 0;
}

}  // namespace

Command addRenderCommand(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "render a scene to EXR (linear) and PNG (sRGB)");
  cmd->add_option("scene", args->scene, "scene file (JSON), e.g. scenes/cornell-box.json")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", args->output,
                  "output image; FILE.exr and FILE.png are both written (default out/<scene>.exr)");
  cmd->add_option("--stats", args->statsPath,
                  "write run statistics (times, passes, settings) as JSON");
  cmd->add_option("--reference", args->reference,
                  "score the render against this image (EXR of the same size, e.g. a path-traced "
                  "render): errors go to the log and to --stats under \"error\" (gspm diff's "
                  "keys; \"masked\": without the pixels that see a light)");
  addSceneFlags(*cmd, args->flags, /*renderOnly=*/true);
  return {cmd, [args] { return runRender(*args); }};
}

}  // namespace gspm::app
