#include "verify/stability_cases.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/camera.hpp"
#include "engine/embree_scene.hpp"
#include "engine/error.hpp"
#include "engine/rng.hpp"
#include "engine/scene_builder.hpp"
#include "engine/scene_loader.hpp"
#include "engine/surface.hpp"
#include "gather/gather_settings.hpp"
#include "photon/photon_render_settings.hpp"
#include "photon/render_settings_table.hpp"

#ifndef GSPM_SCENES_DIR
#define GSPM_SCENES_DIR "scenes"
#endif

namespace gspm {

std::string defaultScenesDir() {
  return GSPM_SCENES_DIR;
}

namespace {

// A case's scene: the grey diffuse material kGrey first, then emitters by
// radiance (engine/scene_builder.hpp turns the faces).
class CaseBuilder : public SceneBuilder {
 public:
  explicit CaseBuilder(std::string name) : SceneBuilder(std::move(name)) {
    material("grey", "diffuse", Color(0.5f));
  }

  static constexpr uint32_t kGrey = 0;

  // An emitter of grey radiance L (albedo 0.5, so photons bounce off it too).
  uint32_t emitter(float radiance) {
    return material("emitter-" + std::to_string(scene().materials.size()), "emissive", Color(0.5f),
                    Color(radiance));
  }
};

float randomPhi(Rng& rng) {
  return 2.0f * kPi * rng.uniform();
}

// The case's random points: uniform on the square |x|, |z| <= half at
// height y, facing +y, each frame turned by a random angle; from the
// suite's seed, stream `stream`.
void addSquarePoints(StabilityCase& c, const StabilityCaseOptions& opt, uint64_t stream, float half,
                     float y) {
  Rng rng(opt.seed, RngDomain::Test, stream);
  for (size_t i = 0; i < opt.pointsPerCase; ++i)
    c.points.push_back({{2.0f * half * rng.uniform() - half, y, 2.0f * half * rng.uniform() - half},
                        {0, 1, 0},
                        randomPhi(rng)});
}

StabilityCase gatherCase(std::string name, std::string stresses, Scene scene) {
  StabilityCase c;
  c.name = std::move(name);
  c.stresses = std::move(stresses);
  c.scene = std::move(scene);
  return c;
}

// ---- a shading point next to a wall, and in a corner of three walls ----

void wallCases(std::vector<StabilityCase>& out, const StabilityCaseOptions& opt) {
  auto build = [] {
    CaseBuilder b("wall-foot");
    const Vec3 room(1, 0.5f, 0);
    b.quadToward({0, 0, -1}, {0, 0, 1}, {2, 0, 1}, {2, 0, -1}, CaseBuilder::kGrey,
                 {0, 1, 0});  // floor
    b.quadToward({0, 0, -1}, {0, 1, -1}, {0, 1, 1}, {0, 0, 1}, b.emitter(1.0f),
                 room);  // wall x = 0
    return b.finish({1.5f, 0.6f, 0}, {0, 0.2f, 0});
  };
  {
    StabilityCase c =
        gatherCase("wall-foot",
                   "floor point at 1e-7..1 from a wall whose bottom edge is the floor's edge "
                   "(the wall covers up to half the hemisphere)",
                   build());
    c.analytic = true;
    const float eps = c.scene.surfaceOffsetBound();
    const float ds[] = {1e-7f, 0.5f * eps, eps, 2.0f * eps, 1e-4f, 1e-3f, 1e-2f, 0.1f, 0.5f, 1.0f};
    Rng rng(opt.seed, RngDomain::Test, 1);
    for (float d : ds)
      for (float z : {-0.5f, 0.0f, 0.37f})
        c.points.push_back({{d, 0, z}, {0, 1, 0}, randomPhi(rng)});
    for (size_t i = 0; i < opt.pointsPerCase; ++i) {
      const float d = std::pow(10.0f, -7.0f * rng.uniform());
      c.points.push_back({{d, 0, 1.6f * rng.uniform() - 0.8f}, {0, 1, 0}, randomPhi(rng)});
    }
    out.push_back(std::move(c));
  }
  {
    StabilityCase c = gatherCase(
        "wall-foot-on-line",
        "floor point exactly on the wall's bottom edge: o lies in the wall's plane", build());
    c.analytic = true;
    c.onEdge = true;
    c.edgeNote =
        "o is in the wall's plane: the wall is seen exactly edge-on, either gather may graze it";
    Rng rng(opt.seed, RngDomain::Test, 2);
    for (size_t i = 0; i < std::max<size_t>(8, opt.pointsPerCase / 4); ++i)
      c.points.push_back({{0, 0, 1.6f * rng.uniform() - 0.8f}, {0, 1, 0}, randomPhi(rng)});
    out.push_back(std::move(c));
  }
  {
    CaseBuilder b("corner");
    const Vec3 inside(0.5f, 0.5f, 0.5f);
    b.quadToward({0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}, b.emitter(1.0f),
                 inside);  // floor y = 0
    b.quadToward({0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}, b.emitter(2.0f),
                 inside);  // wall x = 0
    b.quadToward({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, b.emitter(3.0f),
                 inside);  // wall z = 0
    StabilityCase c =
        gatherCase("corner",
                   "points on each of three emitting walls at 1e-7..0.3 from the other two "
                   "(two walls' edges on the horizon)",
                   b.finish({1.5f, 1.2f, 1.5f}, {0, 0, 0}));
    c.analytic = true;
    const float eps = c.scene.surfaceOffsetBound();
    Rng rng(opt.seed, RngDomain::Test, 3);
    const float ds[] = {1e-7f, eps, 1e-3f, 0.05f, 0.3f};
    for (float d1 : ds)
      for (float d2 : ds) {
        c.points.push_back({{d1, 0, d2}, {0, 1, 0}, randomPhi(rng)});
        c.points.push_back({{0, d1, d2}, {1, 0, 0}, randomPhi(rng)});
        c.points.push_back({{d1, d2, 0}, {0, 0, 1}, randomPhi(rng)});
      }
    out.push_back(std::move(c));
  }
}

// ---- grazing polygons and far polygons ----

// The points hover at y = -eps with normal +y, so that o = x + eps n is the
// origin exactly and the polygons' heights above o's horizon are exact.
void grazingCases(std::vector<StabilityCase>& out, const StabilityCaseOptions& opt) {
  const struct {
    const char* name;
    double angle;
  } angles[] = {{"grazing-1e-3", 1e-3},
                {"grazing-1e-6", 1e-6},
                {"grazing-1e-12", 1e-12},
                {"grazing-1e-30", 1e-30}};
  int index = 0;
  for (const auto& a : angles) {
    CaseBuilder b(a.name);
    const float lo = float(std::tan(a.angle)), lo2 = float(std::tan(2.0 * a.angle));
    // A wall 1 away whose bottom edge is `angle` above the horizon, and
    // opposite it a strip that lies entirely between angle and 2 angle.
    b.quadToward({-1, lo, 1}, {1, lo, 1}, {1, 2, 1}, {-1, 2, 1}, b.emitter(1.0f), {0, 0, 0});
    b.quadToward({-1, lo, -1}, {1, lo, -1}, {1, lo2, -1}, {-1, lo2, -1}, b.emitter(2.0f),
                 {0, 0, 0});
    StabilityCase c =
        gatherCase(a.name,
                   std::string("a wall whose bottom edge and a strip that lies wholly between ") +
                       "the angle and twice it above o's horizon (u, v of the strip ~ 1/angle)",
                   b.finish({0, 0.5f, -0.9f}, {0, 0.3f, 1}));
    c.analytic = true;
    const float eps = c.scene.surfaceOffsetBound();
    c.points.push_back({{0, -eps, 0}, {0, 1, 0}, 0.0f});
    addSquarePoints(c, opt, 10 + uint64_t(index++), 0.4f, -eps);
    out.push_back(std::move(c));
  }
  {
    // Gradient coordinates up to 1e30: bottom edge 1e-24 above the horizon, 1e6 away.
    CaseBuilder b("far-horizon");
    b.quadToward({-1e6f, 1e-24f, 1e6f}, {1e6f, 1e-24f, 1e6f}, {1e6f, 1e5f, 1e6f},
                 {-1e6f, 1e5f, 1e6f}, b.emitter(1.0f), {0, 0, 0});
    StabilityCase c =
        gatherCase("far-horizon",
                   "a wall 1e6 away from 1e-24 to 1e5 above o's horizon: u, v of its bottom "
                   "corners reach 1e30; eps ~ 20",
                   b.finish({0, 1, -10}, {0, 1, 1}));
    c.analytic = true;
    const float eps = c.scene.surfaceOffsetBound();
    addSquarePoints(c, opt, 20, 10.0f, -eps);
    out.push_back(std::move(c));
  }
  {
    CaseBuilder b("far-1e30");
    b.quadToward({-1e30f, 1e20f, 1e30f}, {1e30f, 1e20f, 1e30f}, {1e30f, 1e30f, 1e30f},
                 {-1e30f, 1e30f, 1e30f}, b.emitter(1.0f), {0, 0, 0});
    StabilityCase c = gatherCase(
        "far-1e30",
        "a wall 1e30 away and 1e30 tall (coordinates near float's range; the scene frame "
        "scales by 2^-71)",
        b.finish({0, 0, -1e29f}, {0, 1e29f, 1e30f}));
    c.analytic = true;
    const float eps = c.scene.surfaceOffsetBound();
    Rng rng(opt.seed, RngDomain::Test, 21);
    for (size_t i = 0; i < opt.pointsPerCase; ++i)
      c.points.push_back({c.scene.frame.toLocal({1e28 * (rng.uniformDouble() - 0.5), 0.0,
                                                 1e28 * (rng.uniformDouble() - 0.5)}) -
                              Vec3(0, eps, 0),
                          {0, 1, 0},
                          randomPhi(rng)});
    out.push_back(std::move(c));
  }
}

// ---- the shading point on an edge, on a vertex, coplanar neighbours, a crease, a thin slab ----

void edgeCases(std::vector<StabilityCase>& out, const StabilityCaseOptions& opt) {
  // A floor and a ceiling, each a fan of 8 triangles around the y axis, so
  // that x = 0 is a vertex shared by 8 coplanar triangles and the zenith
  // sample passes through the ceiling's centre vertex.
  auto fans = [](const char* name) {
    CaseBuilder b(name);
    const uint32_t light = b.emitter(1.0f);
    for (int k = 0; k < 8; ++k) {
      const float a0 = float(k) * kPi / 4.0f, a1 = float(k + 1) * kPi / 4.0f;
      // Corners of a square of half-size 1 (exact at the axes and diagonals).
      auto corner = [](float ang, float y) {
        const float c = std::cos(ang), s = std::sin(ang);
        const float m = std::max(std::abs(c), std::abs(s));
        return Vec3(std::round(1e6f * c / m) / 1e6f, y, std::round(1e6f * s / m) / 1e6f);
      };
      b.triangleToward({0, 0, 0}, corner(a0, 0), corner(a1, 0), CaseBuilder::kGrey, {0, 1, 0});
      b.triangleToward({0, 1, 0}, corner(a0, 1), corner(a1, 1), light, {0, 0, 0});
    }
    return b.finish({0, 0.5f, -2.5f}, {0, 0.5f, 0});
  };
  {
    StabilityCase c =
        gatherCase("on-vertex",
                   "x on the vertex shared by 8 coplanar floor triangles, under the vertex shared "
                   "by 8 ceiling triangles; sample lines along the ceiling's edges",
                   fans("on-vertex"));
    c.analytic = true;
    c.onEdge = true;
    c.edgeNote =
        "the zenith sample hits the ceiling's shared vertex and, at phi = k pi/4, whole sample "
        "lines "
        "run along shared edges: which of two equal triangles is seen is arbitrary";
    Rng rng(opt.seed, RngDomain::Test, 30);
    for (int k = 0; k < 8; ++k) c.points.push_back({{0, 0, 0}, {0, 1, 0}, float(k) * kPi / 4.0f});
    for (size_t i = 0; i < opt.pointsPerCase / 2; ++i)
      c.points.push_back({{0, 0, 0}, {0, 1, 0}, randomPhi(rng)});
    out.push_back(std::move(c));
  }
  {
    StabilityCase c = gatherCase(
        "on-edge",
        "x on edges shared by coplanar floor triangles, under the ceiling's shared edges",
        fans("on-edge"));
    c.analytic = true;
    c.onEdge = true;
    c.edgeNote =
        "at phi = 0 the sample lines through the zenith run exactly along the ceiling edge above x";
    Rng rng(opt.seed, RngDomain::Test, 31);
    for (float r : {1e-7f, 0.1f, 0.5f, 0.999f}) {
      c.points.push_back({{r, 0, 0}, {0, 1, 0}, 0.0f});
      c.points.push_back({{0, 0, r}, {0, 1, 0}, 0.0f});
      c.points.push_back({{r, 0, r}, {0, 1, 0}, kPi / 4.0f});
      c.points.push_back({{-r, 0, 0}, {0, 1, 0}, randomPhi(rng)});
    }
    out.push_back(std::move(c));
  }
  {
    StabilityCase c =
        gatherCase("coplanar-neighbours",
                   "random points on a fan of coplanar floor triangles (all at z = -eps from o: "
                   "culled) under an emitting ceiling",
                   fans("coplanar-neighbours"));
    c.analytic = true;
    addSquarePoints(c, opt, 32, 0.95f, 0.0f);
    out.push_back(std::move(c));
  }
  {
    // A floor that folds up by 1e-3 rad at z = 0: the rising half crosses
    // o's horizon eps / 1e-3 away from the crease.
    CaseBuilder b("crease-1e-3");
    const float rise = float(std::tan(1e-3));
    b.quadToward({-1, 0, -1}, {1, 0, -1}, {1, 0, 0}, {-1, 0, 0}, CaseBuilder::kGrey, {0, 1, 0});
    b.quadToward({-1, 0, 0}, {1, 0, 0}, {1, 10 * rise, 10}, {-1, 10 * rise, 10}, b.emitter(1.0f),
                 {0, 1, 0});
    StabilityCase c =
        gatherCase("crease-1e-3",
                   "points on and beside a 1e-3 rad concave crease: the neighbour triangle "
                   "straddles o's horizon",
                   b.finish({0, 1, -2}, {0, 0, 1}));
    c.analytic = true;
    const float eps = c.scene.surfaceOffsetBound();
    Rng rng(opt.seed, RngDomain::Test, 33);
    for (float d : {0.0f, 1e-7f, eps, 1e-3f, 0.1f, 0.9f})
      for (int k = 0; k < 3; ++k)
        c.points.push_back({{0.5f * float(k) - 0.5f, 0, -d}, {0, 1, 0}, randomPhi(rng)});
    out.push_back(std::move(c));
  }
  {
    // A slab 1e-6 thick in z, standing at x in [1, 2]; from z = 0 it is seen exactly edge-on.
    CaseBuilder b("thin-slab");
    const float h = 5e-7f;
    const uint32_t face = b.emitter(1.0f), side = b.emitter(2.0f);
    const Vec3 c0(1.5f, 0.5f, 0.0f);
    auto outward = [&](const Vec3& n) { return c0 + 10.0f * n; };
    b.quadToward({1, 0, -h}, {2, 0, -h}, {2, 1, -h}, {1, 1, -h}, face, outward({0, 0, -1}));
    b.quadToward({1, 0, h}, {2, 0, h}, {2, 1, h}, {1, 1, h}, face, outward({0, 0, 1}));
    b.quadToward({1, 0, -h}, {1, 1, -h}, {1, 1, h}, {1, 0, h}, side, outward({-1, 0, 0}));
    b.quadToward({2, 0, -h}, {2, 1, -h}, {2, 1, h}, {2, 0, h}, side, outward({1, 0, 0}));
    b.quadToward({1, 1, -h}, {2, 1, -h}, {2, 1, h}, {1, 1, h}, side, outward({0, 1, 0}));
    b.quadToward({1, 0, -h}, {2, 0, -h}, {2, 0, h}, {1, 0, h}, side, outward({0, -1, 0}));
    StabilityCase c =
        gatherCase("thin-slab",
                   "an emitting slab 1e-6 thick seen exactly edge-on and from 1e-7..1e-2 off its "
                   "plane (convex: its front faces are unoccluded)",
                   b.finish({-1, 0.5f, 0}, {1.5f, 0.5f, 0}));
    c.analytic = true;
    c.onEdge = true;
    c.edgeNote =
        "from z = 0 the slab's big faces are edge-on and its 1e-6 end face is thinner than a "
        "sample "
        "spacing: samples fall on the slab's edges";
    Rng rng(opt.seed, RngDomain::Test, 34);
    for (float z : {0.0f, 1e-7f, -1e-7f, 1e-5f, 1e-3f, -1e-2f})
      for (int k = 0; k < 4; ++k)
        c.points.push_back({{0, 0.3f * float(k), z}, {1, 0, 0}, randomPhi(rng)});
    out.push_back(std::move(c));
  }
}

// ---- slivers and degenerate triangles ----

void triangleCases(std::vector<StabilityCase>& out, const StabilityCaseOptions& opt) {
  auto ceilingPoints = [&](StabilityCase& c, uint64_t stream) {
    addSquarePoints(c, opt, stream, 0.8f, 0.0f);
  };
  {
    // A ceiling square cut with a vertex 1e-6 off its diagonal: one sliver
    // of aspect ~1e6 (radiance 2) between watertight neighbours (radiance 1).
    CaseBuilder b("sliver");
    const uint32_t one = b.emitter(1.0f), two = b.emitter(2.0f);
    const Vec3 A(-1, 1, -1), B(1, 1, -1), C(1, 1, 1), D(-1, 1, 1), M(1e-6f, 1, -1e-6f);
    const Vec3 below(0, 0, 0);
    b.triangleToward(A, B, M, one, below);
    b.triangleToward(B, C, M, one, below);
    b.triangleToward(A, M, C, two, below);  // the sliver: length 2.8, width 1.4e-6
    b.triangleToward(A, C, D, one, below);
    StabilityCase c =
        gatherCase("sliver", "an emitting ceiling with a sliver of aspect 1e6 along its diagonal",
                   b.finish({0, -1, 0}, {0, 1, 0.01f}));
    c.analytic = true;
    ceilingPoints(c, 40);
    out.push_back(std::move(c));
  }
  {
    CaseBuilder b("degenerate");
    const uint32_t one = b.emitter(1.0f), bright = b.emitter(5.0f);
    b.quadToward({-1, 1, -1}, {1, 1, -1}, {1, 1, 1}, {-1, 1, 1}, one, {0, 0, 0});
    const Vec3 p(0.1f, 0.5f, 0.2f), q(-0.3f, 0.5f, 0.4f);
    b.triangle(p, p, p, bright);                       // a point
    b.triangle(p, p, q, bright);                       // two equal vertices
    b.triangle(p, q, 0.5f * (p + q), bright);          // collinear
    b.triangle(p, q, 2.0f * q - p, bright);            // collinear, outside
    b.triangle(q, p + Vec3(0, 0, 1e-30f), p, bright);  // area below float's reach
    StabilityCase c =
        gatherCase("degenerate",
                   "zero-area triangles (a point, equal vertices, collinear) under an emitting "
                   "ceiling: neither block nor emit, no NaN normal",
                   b.finish({0, -1, 0}, {0, 1, 0.01f}));
    c.analytic = true;
    ceilingPoints(c, 41);
    out.push_back(std::move(c));
  }
}

// ---- lights ----

void lightCases(std::vector<StabilityCase>& out, const StabilityCaseOptions& opt) {
  auto stiff = [] {
    CaseBuilder b("stiff-lights");
    const Vec3 below(0, 0, 0);
    b.quadToward({-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}, CaseBuilder::kGrey, {0, 1, 0});
    b.quadToward({-1, 1, -1}, {0, 1, -1}, {0, 1, 1}, {-1, 1, 1}, b.emitter(1.0f), below);
    b.quadToward({0.2f, 1, 0}, {0.21f, 1, 0}, {0.21f, 1, 0.01f}, {0.2f, 1, 0.01f}, b.emitter(1e6f),
                 below);
    return b.finish({0, 0.5f, -2.5f}, {0, 0.5f, 0});
  };
  auto away = [] {
    CaseBuilder b("light-facing-away");
    b.quadToward({-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}, CaseBuilder::kGrey, {0, 1, 0});
    b.quadToward({-0.5f, 1, -0.5f}, {0.5f, 1, -0.5f}, {0.5f, 1, 0.5f}, {-0.5f, 1, 0.5f},
                 b.emitter(1.0f), {0, 5, 0});
    return b.finish({0, 0.5f, -2.5f}, {0, 0.5f, 0});
  };
  auto floorPoints = [&](StabilityCase& c, uint64_t stream) {
    addSquarePoints(c, opt, stream, 0.95f, 0.0f);
  };
  {
    StabilityCase c = gatherCase(
        "stiff-lights", "a 0.01 x 0.01 light of radiance 1e6 beside a 1 x 2 light of radiance 1",
        stiff());
    c.analytic = true;
    floorPoints(c, 50);
    out.push_back(std::move(c));
  }
  {
    StabilityCase c =
        gatherCase("light-facing-away",
                   "a light over the floor facing up, away from everything (E = 0)", away());
    c.analytic = true;
    floorPoints(c, 51);
    out.push_back(std::move(c));
  }
  // The photon map on the same scenes.
  auto photonCase = [&](std::string name, std::string stresses, Scene scene, int64_t photons, int k,
                        uint64_t stream) {
    StabilityCase c = gatherCase(std::move(name), std::move(stresses), std::move(scene));
    c.kind = StabilityCaseKind::Photon;
    c.photon = RenderSettings{};
    c.photon.integrator = IntegratorKind::Photon;
    c.photon.parts.get<GatherSettings>().method = GatherMethod::Projection;
    PhotonRenderSettings& p = c.photon.parts.get<PhotonRenderSettings>();
    p.indirect = IndirectMode::Photons;
    p.photons = photons;
    p.causticPhotons = 0;
    p.k = k;
    c.photon.spp = 1;
    c.points = randomSurfacePoints(c.scene, opt.pointsPerCase, opt.seed + stream);
    return c;
  };
  out.push_back(photonCase("photon-stiff-lights",
                           "photons emitted by power from lights of radiance 1 and 1e6", stiff(),
                           20000, 64, 52));
  out.push_back(photonCase("photon-zero-stored",
                           "photon pass where every photon escapes: zero photons stored", away(),
                           5000, 64, 53));
  {
    CaseBuilder b("room");
    const Vec3 in(0, 0.5f, 0);
    b.quadToward({-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}, CaseBuilder::kGrey, in);
    b.quadToward({-1, 1, -1}, {1, 1, -1}, {1, 1, 1}, {-1, 1, 1}, b.emitter(1.0f), in);
    b.quadToward({-1, 0, -1}, {-1, 1, -1}, {-1, 1, 1}, {-1, 0, 1}, CaseBuilder::kGrey, in);
    b.quadToward({1, 0, -1}, {1, 1, -1}, {1, 1, 1}, {1, 0, 1}, CaseBuilder::kGrey, in);
    Scene room = b.finish({0, 0.5f, -0.99f}, {0, 0.4f, 1});
    out.push_back(photonCase("photon-k-exceeds-stored",
                             "k = 64 with only 20 photons emitted into a closed room",
                             std::move(room), 20, 64, 54));
  }
  {
    CaseBuilder b("one-light");
    b.quadToward({-1, 1, -1}, {1, 1, -1}, {1, 1, 1}, {-1, 1, 1}, b.emitter(1.0f), {0, 0, 0});
    out.push_back(photonCase("photon-empty-scene",
                             "a scene that is only a light: every photon escapes",
                             b.finish({0, -1, -1}, {0, 1, 0}), 5000, 64, 55));
  }
  {
    CaseBuilder b("one-triangle");
    b.triangleToward({-1, 1, -1}, {1, 1, -1}, {0, 1, 1}, b.emitter(1.0f), {0, 0, 0});
    Scene one = b.finish({0, -1, -1}, {0, 1, 0});
    StabilityCase g = gatherCase("one-triangle",
                                 "a scene of one emitting triangle, gathered from below and from "
                                 "the triangle itself",
                                 one);
    g.analytic = true;
    Rng rng(opt.seed, RngDomain::Test, 56);
    for (size_t i = 0; i < opt.pointsPerCase; ++i) {
      const Vec3 x(1.6f * rng.uniform() - 0.8f, rng.uniform(), 1.6f * rng.uniform() - 0.8f);
      g.points.push_back({x, {0, 1, 0}, randomPhi(rng)});
    }
    g.points.push_back({{0, 1, 0}, {0, -1, 0}, 0.3f});  // on the light, looking down
    g.points.push_back({{0, 1, 0}, {0, 1, 0}, 0.3f});   // on the light, looking up
    out.push_back(std::move(g));
    out.push_back(photonCase("photon-one-triangle",
                             "photon pass over a scene of one emitting triangle", std::move(one),
                             5000, 64, 57));
  }
  {
    CaseBuilder b("empty-but-a-light");
    b.quadToward({-1, 1, -1}, {1, 1, -1}, {1, 1, 1}, {-1, 1, 1}, b.emitter(1.0f), {0, 0, 0});
    StabilityCase g =
        gatherCase("empty-scene-light", "nothing but a light: points below it and on it",
                   b.finish({0, -1, -1}, {0, 1, 0}));
    g.analytic = true;
    Rng rng(opt.seed, RngDomain::Test, 58);
    for (size_t i = 0; i < opt.pointsPerCase; ++i)
      g.points.push_back(
          {{4.0f * rng.uniform() - 2.0f, 2.0f * rng.uniform() - 1.0f, 4.0f * rng.uniform() - 2.0f},
           {0, 1, 0},
           randomPhi(rng)});
    out.push_back(std::move(g));
  }
}

// ---- the Cornell box, scaled and translated ----

// First diffuse hit through the centres of a grid of `side` x `side` pixels.
std::vector<GatherPoint> pixelPoints(const Scene& scene, int side, uint64_t seed) {
  EmbreeScene embree(scene, 1);
  std::vector<GatherPoint> out;
  const Camera cam(scene, side, side);
  Rng rng(seed, RngDomain::Test, 60);
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      const Ray r = cam.generateRay(float(x) + 0.5f, float(y) + 0.5f);
      const RayHit h = embree.intersect(r);
      const float phi = 2.0f * kPi * rng.uniform();
      if (!h.hit()) continue;
      const SurfaceHit s = makeSurfaceHit(scene, r, h);
      if (s.material->isDiffuse()) out.push_back({s.p, s.n, phi});
    }
  return out;
}

void cornellCases(std::vector<StabilityCase>& out, const StabilityCaseOptions& opt) {
  const std::string path = opt.scenesDir + "/cornell-box.json";
  const std::string text = readSceneFile(path);
  StabilityCase original =
      gatherCase("cornell", "the Cornell box as published (the reference of the next three)",
                 parseScene(text, path, opt.scenesDir, renderSettingDescriptions()));
  original.points = pixelPoints(original.scene, 16, opt.seed);
  const auto random = randomSurfacePoints(original.scene, opt.pointsPerCase, opt.seed);
  original.points.insert(original.points.end(), random.begin(), random.end());

  const struct {
    const char* name;
    const char* stresses;
    double scale;
    double translate;
  } copies[] = {
      {"cornell-scale-1e-4", "the Cornell box scaled by 1e-4 (0.056 across)", 1e-4, 0.0},
      {"cornell-scale-1e6", "the Cornell box scaled by 1e6 (5.6e8 across)", 1e6, 0.0},
      {"cornell-translate-1e6",
       "the Cornell box translated by (1e6, 1e6, 1e6): float spacing 0.0625 there", 1.0, 1e6},
  };
  std::vector<StabilityCase> made;
  for (const auto& cp : copies) {
    nlohmann::json j = nlohmann::json::parse(text);
    j["transform"] = {{"scale", cp.scale},
                      {"translate", {cp.translate, cp.translate, cp.translate}}};
    StabilityCase c =
        gatherCase(cp.name, cp.stresses,
                   parseScene(j.dump(), std::string(cp.name) + " (cornell-box.json + transform)",
                              opt.scenesDir, renderSettingDescriptions()));
    c.sameAs = original.name;
    for (const GatherPoint& p : original.points) {
      GatherPoint q = p;
      q.x = c.scene.frame.toLocal(cp.scale * original.scene.frame.toWorld(p.x) +
                                  glm::dvec3(cp.translate));
      c.points.push_back(q);
    }
    made.push_back(std::move(c));
  }
  out.push_back(std::move(original));
  for (StabilityCase& c : made) out.push_back(std::move(c));
}

// ---- input the loader must reject ----

void badInputCases(std::vector<StabilityCase>& out) {
  const struct {
    const char* name;
    const char* stresses;
    const char* file;
    const char* error;
  } bad[] = {
      {"bad-nan-vertex", "an OBJ vertex with a NaN coordinate", "extreme/bad-nan-vertex.json",
       "non-finite"},
      {"bad-inf-vertex", "an OBJ vertex with an infinite coordinate", "extreme/bad-inf-vertex.json",
       "non-finite"},
      {"bad-overflow-vertex", "an OBJ vertex of 1e39, beyond float's range",
       "extreme/bad-overflow-vertex.json", "overflows"},
      {"bad-transform-overflow",
       "a finite quad that the scene transform pushes beyond float's range",
       "extreme/bad-transform-overflow.json", "overflow"},
  };
  for (const auto& b : bad) {
    StabilityCase c;
    c.name = b.name;
    c.stresses = b.stresses;
    c.kind = StabilityCaseKind::BadInput;
    c.badFile = b.file;
    c.expectedError = b.error;
    out.push_back(std::move(c));
  }
}

}  // namespace

std::vector<StabilityCase> stabilityCases(const StabilityCaseOptions& options) {
  std::vector<StabilityCase> out;
  wallCases(out, options);
  grazingCases(out, options);
  edgeCases(out, options);
  triangleCases(out, options);
  lightCases(out, options);
  cornellCases(out, options);
  badInputCases(out);
  return out;
}

}  // namespace gspm
