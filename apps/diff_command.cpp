// gspm diff: the error of one image against a reference (B), printed as a
// table, optionally without the pixels that see a light (--scene), as JSON
// and as a false-colour difference PNG.
#include <cstdio>
#include <filesystem>
#include <optional>

#include "apps/command.hpp"
#include "apps/output_checks.hpp"
#include "engine/error.hpp"
#include "engine/image_io.hpp"
#include "engine/scene_loader.hpp"
#include "photon/render_settings_table.hpp"
#include "verify/difference_image.hpp"
#include "verify/emitter_mask.hpp"
#include "verify/image_inputs.hpp"
#include "verify/image_metrics.hpp"

namespace gspm::app {

namespace {

struct DiffArgs {
  std::string image, reference, jsonPath, pngPath, scene;
  std::string scale = "log";
  double scaleMax = 0.0;
  double decades = 4.0;
};

std::string where(const ErrorMetrics& m) {
  return "(" + std::to_string(m.maxErrorX) + ", " + std::to_string(m.maxErrorY) + ")";
}

void printTable(const ImageMetrics& m, const DiffArgs& a, int width, int height) {
  const bool masked = !a.scene.empty();
  std::printf("%s against %s (%dx%d)\n", a.image.c_str(), a.reference.c_str(), width, height);
  std::printf("%-26s %14s", "", "full image");
  if (masked) std::printf("   %s", "without pixels that see a light");
  std::printf("\n");
  const auto row = [&](const char* name, double full, double kept) {
    std::printf("%-26s %14.6g", name, full);
    if (masked) std::printf("   %14.6g", kept);
    std::printf("\n");
  };
  row("rmse", m.full.rmse, m.masked.rmse);
  char relName[64];
  std::snprintf(relName, sizeof relName, "relative mse (eps %g)", kRelMseEpsilon);
  row(relName, m.full.relMse, m.masked.relMse);
  row("mean absolute error", m.full.mae, m.masked.mae);
  row("mean rel. luminance diff", m.full.meanRelDiff, m.masked.meanRelDiff);
  row("largest pixel error", m.full.maxError, m.masked.maxError);
  std::printf("%-26s %14s", "  at pixel (x, y)", where(m.full).c_str());
  if (masked) std::printf("   %14s", where(m.masked).c_str());
  std::printf("\n");
  if (masked)
    std::printf("%zu of %zu pixels see a light of %s directly and are left out\n",
                m.maskedOutPixels, m.full.pixels, a.scene.c_str());
}

int runDiff(const DiffArgs& a) {
  // Every check before any output, so bad input leaves no file behind.
  if (!a.pngPath.empty()) {
    if (std::filesystem::path(a.pngPath).extension() != ".png")
      throw InputError(
          "-o", "",
          "the difference image is a PNG: the name must end in .png, got '" + a.pngPath + "'");
    checkOutputFile(a.pngPath, "-o");
  }
  if (!a.jsonPath.empty()) checkOutputFile(a.jsonPath, "--json");
  // The sizes from the headers first: images of different sizes (a short
  // file claiming 16000x16000, say) are refused before either is decoded.
  checkSameSize(readInputImageSize(a.image), readInputImageSize(a.reference),
                {a.image, a.reference});
  const Image image = readInputImage(a.image);
  const Image reference = readInputImage(a.reference);
  const ImageNames names{a.image, a.reference};
  checkComparable(image, reference, names);

  std::optional<PixelMask> mask;
  if (!a.scene.empty()) {
    // (a scene without a camera is an InputError)
    const Scene scene = loadScene(a.scene, renderSettingDescriptions());
    mask = emitterMask(scene, reference.width, reference.height);
  }
  const ImageMetrics m = measureError(image, reference, mask ? &*mask : nullptr, names);
  std::optional<DifferenceImage> picture;
  if (!a.pngPath.empty()) {
    DifferenceImageOptions opt;
    opt.scale = a.scale == "linear" ? DifferenceScale::Linear : DifferenceScale::Log;
    opt.high = a.scaleMax;
    opt.decades = a.decades;
    picture = makeDifferenceImage(image, reference, opt, names);
  }

  printTable(m, a, reference.width, reference.height);
  if (picture) {
    writeDifferencePng(a.pngPath, *picture);
    std::printf(
        "wrote %s: per-pixel RMS of the difference over RGB, viridis, %s scale %.3g to "
        "%.3g%s\n",
        a.pngPath.c_str(), a.scale.c_str(), picture->low, picture->high,
        picture->labelled ? ""
                          : " (no font for the bar's labels: the scale is in the "
                            "PNG's metadata, gspm:scale_low and gspm:scale_high)");
  }
  if (!a.jsonPath.empty()) {
    nlohmann::json j = toJson(m);
    j["image"] = a.image;
    j["reference"] = a.reference;
    j["width"] = reference.width;
    j["height"] = reference.height;
    j["mask"] = a.scene.empty() ? "none" : "pixels that see a light directly";
    j["scene"] = a.scene.empty() ? nlohmann::json(nullptr) : nlohmann::json(a.scene);
    if (picture)
      j["difference_image"] = {{"file", a.pngPath},
                               {"scale", a.scale},
                               {"low", picture->low},
                               {"high", picture->high},
                               {"labelled", picture->labelled}};
    writeTextAtomically(a.jsonPath, j.dump(2) + "\n");
  }
  return 0;
}

}  // namespace

Command addDiffCommand(CLI::App& app) {
  auto args = std::make_shared<DiffArgs>();
  CLI::App* cmd = app.add_subcommand(
      "diff",
      "the error of image A against reference B: RMSE, relative MSE, mean absolute error, "
      "largest pixel error; a false-colour difference image");
  cmd->add_option("image", args->image, "A: the image to score (EXR, or any format OIIO reads)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("reference", args->reference, "B: the reference, of the same size as A")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--json", args->jsonPath,
                  "write every metric as JSON (snake_case keys: rmse, rel_mse, rel_mse_epsilon, "
                  "mae, max_error, max_error_x, max_error_y, masked {...}, masked_pixels)");
  cmd->add_option("-o,--output", args->pngPath,
                  "write the false-colour difference image (PNG): per pixel the RMS over RGB of "
                  "A - B through viridis, with a colour bar on the right");
  cmd->add_option("--scene", args->scene,
                  "the scene both were rendered from: also score without the pixels whose "
                  "primary rays (centre and corners) hit a light")
      ->check(CLI::ExistingFile);
  cmd->add_option("--scale", args->scale,
                  "colour scale of -o: log (default; --decades powers of ten below the top) or "
                  "linear (from 0)")
      ->check(CLI::IsMember({"log", "linear"}));
  cmd->add_option("--scale-max", args->scaleMax,
                  "difference at the top of the colour bar (default 0: the largest pixel error), "
                  "to give several images one scale")
      ->check(CLI::Range(0.0, 1e30));
  cmd->add_option("--decades", args->decades,
                  "log scale: powers of ten between the bottom and the top of the bar (default 4)")
      ->check(CLI::Range(0.1, 30.0));
  return {cmd, [args] { return runDiff(*args); }};
}

}  // namespace gspm::app
