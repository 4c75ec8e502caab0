// The projection gather alone at fixed points of a scene file, for counting
// its instructions under callgrind (docs/gather.md: "How the instruction
// counts here were taken") and for quick timings of one change:
//
//   gather_points SCENE SAMPLES [POINTS] [REPETITIONS]
//
// loads SCENE (e.g. one of `gspm bench gather --write-scenes DIR`), builds
// GradientSpaceGather<float> over the sample set SAMPLES (geodesic:2113),
// gathers once at POINTS (default 200) random surface points (seed 0) to
// warm up, then REPETITIONS (default 5) timed passes, and prints the
// minimum and median CPU time a point, the work a point and a checksum of
// the hits (the same hits give the same checksum). Instructions a point:
// callgrind's total at 3 repetitions minus that at 1, divided by 2 POINTS.
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "engine/scene_loader.hpp"
#include "gather/gather_comparison.hpp"
#include "gather/gradient_space_gather.hpp"
#include "gather/sample_set_factory.hpp"
#include "photon/render_settings_table.hpp"

namespace {

double threadSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace gspm;
  if (argc < 3 || argc > 5) {
    std::fprintf(stderr, "usage: %s SCENE SAMPLES [POINTS] [REPETITIONS]\n", argv[0]);
    return 2;
  }
  try {
    const size_t points = argc > 3 ? std::stoul(argv[3]) : 200;
    const int repetitions = argc > 4 ? std::stoi(argv[4]) : 5;
    if (points == 0 || repetitions < 1) throw std::invalid_argument("POINTS and REPETITIONS >= 1");
    const Scene scene = loadScene(argv[1], renderSettingDescriptions());
    const GradientSpaceGather<float> gather(scene, sampleSetFromSpec(argv[2]));
    std::vector<GatherFrame> frames;
    for (const GatherPoint& p : randomSurfacePoints(scene, points, 0))
      frames.push_back(GatherFrame::at(p.x, p.n, gatherOffset(scene, p), p.phi));
    GatherContext ctx;
    double nodes = 0.0, polygons = 0.0, checksum = 0.0;
    for (const GatherFrame& f : frames) {  // warm-up, and the work and hits
      gather.gather(f, ctx);
      nodes += ctx.work.nodesVisited;
      polygons += ctx.work.polygonsProjected;
      for (size_t i = 0; i < ctx.hits.triangle.size(); ++i)
        checksum += ctx.hits.triangle[i] * 1e-6 +
                    (std::isfinite(ctx.hits.height[i]) ? double(ctx.hits.height[i]) : 0.0);
    }
    std::vector<double> us;
    for (int r = 0; r < repetitions; ++r) {
      const double t0 = threadSeconds();
      for (const GatherFrame& f : frames) gather.gather(f, ctx);
      us.push_back((threadSeconds() - t0) * 1e6 / double(frames.size()));
    }
    std::sort(us.begin(), us.end());
    const double n = double(frames.size());
    std::printf("%s %s: min %.2f median %.2f us a point; nodes %.1f polygons %.1f; checksum %.9g\n",
                argv[1], argv[2], us.front(), us[us.size() / 2], nodes / n, polygons / n, checksum);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gather_points: %s\n", e.what());
    return 2;
  }
  return 0;
}
