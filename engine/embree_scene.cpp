#include "engine/embree_scene.hpp"

#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <xmmintrin.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "engine/error.hpp"

namespace gspm {

void enableFlushToZero() {
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

namespace {

void embreeErrorCallback(void*, RTCError code, const char* message) {
  // Embree reports from inside its calls; remember nothing, just say it.
  std::fprintf(stderr, "gspm: embree error %d: %s\n", static_cast<int>(code),
               message ? message : "");
}

// A context whose filter accepts only hits on the front side of their
// triangle (the ray comes from where the face normal points): the second
// query of the coincident-face rule.
struct FrontFacesOnly {
  RTCIntersectContext context;  // first: Embree hands the filter a pointer to it
  const Vec3* faceNormal;
};

void acceptFrontFaces(const RTCFilterFunctionNArguments* args) {
  const auto* self = reinterpret_cast<const FrontFacesOnly*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const Vec3 n = self->faceNormal[RTCHitN_primID(args->hit, args->N, i)];
    const float facing = n.x * RTCRayN_dir_x(args->ray, args->N, i) +
                         n.y * RTCRayN_dir_y(args->ray, args->N, i) +
                         n.z * RTCRayN_dir_z(args->ray, args->N, i);
    if (!(facing < 0.0f)) args->valid[i] = 0;
  }
}

void initFrontFacesOnly(FrontFacesOnly& c, const Scene& scene) {
  rtcInitIntersectContext(&c.context);
  c.context.filter = acceptFrontFaces;
  c.faceNormal = scene.faceNormal.data();
}

void initRayHit(RTCRayHit& rh, const Ray& ray) {
  rh.ray.org_x = ray.origin.x;
  rh.ray.org_y = ray.origin.y;
  rh.ray.org_z = ray.origin.z;
  rh.ray.dir_x = ray.dir.x;
  rh.ray.dir_y = ray.dir.y;
  rh.ray.dir_z = ray.dir.z;
  rh.ray.tnear = ray.tnear;
  rh.ray.tfar = ray.tfar;
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;  // masks are compiled in: 0 misses everything
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

}  // namespace

struct EmbreeScene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
};

EmbreeScene::EmbreeScene(const Scene& scene, int buildThreads)
    : scene_(scene), impl_(std::make_unique<Impl>()) {
  const std::string config = buildThreads > 0 ? "threads=" + std::to_string(buildThreads) : "";
  impl_->device = rtcNewDevice(config.empty() ? nullptr : config.c_str());
  if (!impl_->device) throw InternalError("embree: rtcNewDevice failed");
  rtcSetDeviceErrorFunction(impl_->device, embreeErrorCallback, nullptr);
  impl_->scene = rtcNewScene(impl_->device);
  // The coincident-face rule's second query filters through its context.
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);

  if (scene.triangleCount() > 0) {
    RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* verts = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                              RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                              scene.positions.size()));
    for (size_t i = 0; i < scene.positions.size(); ++i) {
      verts[3 * i + 0] = scene.positions[i].x;
      verts[3 * i + 1] = scene.positions[i].y;
      verts[3 * i + 2] = scene.positions[i].z;
    }
    auto* idx = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(unsigned), scene.triangleCount()));
    for (size_t i = 0; i < scene.triangleCount(); ++i) {
      idx[3 * i + 0] = scene.triangles[i].x;
      idx[3 * i + 1] = scene.triangles[i].y;
      idx[3 * i + 2] = scene.triangles[i].z;
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(impl_->scene, geom, 0);  // one geometry: primID == triangle index
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(impl_->scene);
}

EmbreeScene::~EmbreeScene() {
  if (impl_->scene) rtcReleaseScene(impl_->scene);
  if (impl_->device) rtcReleaseDevice(impl_->device);
}

RayHit EmbreeScene::intersect(const Ray& ray) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  initRayHit(rh, ray);
  rtcIntersect1(impl_->scene, &ctx, &rh);
  RayHit hit;
  if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
    hit.triangle = rh.hit.primID;
    hit.t = rh.ray.tfar;
    hit.b1 = rh.hit.u;
    hit.b2 = rh.hit.v;
    if (backFacing(hit.triangle, ray.dir)) preferFrontFace(ray, hit);
  }
  return hit;
}

bool EmbreeScene::backFacing(uint32_t triangle, const Vec3& dir) const {
  return !(glm::dot(scene_.faceNormal[triangle], dir) < 0.0f);
}

void EmbreeScene::preferFrontFace(const Ray& ray, RayHit& hit) const {
  FrontFacesOnly ctx;
  initFrontFacesOnly(ctx, scene_);
  RTCRayHit rh;
  // From a hair before t: Embree's near bound is exclusive, and the front
  // face may lie at exactly t (the back face is filtered out anyway).
  initRayHit(
      rh, Ray{ray.origin, ray.dir, std::max(ray.tnear, hit.t * (1.0f - kCoincidentFaceTolerance)),
              hit.t * (1.0f + kCoincidentFaceTolerance)});
  rtcIntersect1(impl_->scene, &ctx.context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return;
  hit.triangle = rh.hit.primID;
  hit.t = rh.ray.tfar;
  hit.b1 = rh.hit.u;
  hit.b2 = rh.hit.v;
}

bool EmbreeScene::occluded(const Ray& ray) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay r;
  r.org_x = ray.origin.x;
  r.org_y = ray.origin.y;
  r.org_z = ray.origin.z;
  r.dir_x = ray.dir.x;
  r.dir_y = ray.dir.y;
  r.dir_z = ray.dir.z;
  r.tnear = ray.tnear;
  r.tfar = ray.tfar;
  r.time = 0.0f;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
  rtcOccluded1(impl_->scene, &ctx, &r);
  return r.tfar < 0.0f;  // Embree sets tfar = -inf on a hit
}

void EmbreeScene::intersectFromOrigin(const Vec3& origin, const Vec3* dirs, int count, float tnear,
                                      RayHit* hits) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);  // INCOHERENT: COHERENT measured slower here
  alignas(64) RTCRayHit16 rh;
  alignas(64) int valid[16];
  for (int start = 0; start < count; start += 16) {
    const int n = std::min(16, count - start);
    for (int j = 0; j < 16; ++j) {
      const bool on = j < n;
      valid[j] = on ? -1 : 0;
      const Vec3 d = on ? dirs[start + j] : Vec3(0.0f, 0.0f, 1.0f);
      rh.ray.org_x[j] = origin.x;
      rh.ray.org_y[j] = origin.y;
      rh.ray.org_z[j] = origin.z;
      rh.ray.dir_x[j] = d.x;
      rh.ray.dir_y[j] = d.y;
      rh.ray.dir_z[j] = d.z;
      rh.ray.tnear[j] = tnear;
      rh.ray.tfar[j] = kInfinity;
      rh.ray.time[j] = 0.0f;
      rh.ray.mask[j] = 0xFFFFFFFFu;
      rh.ray.id[j] = 0;
      rh.ray.flags[j] = 0;
      rh.hit.geomID[j] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.primID[j] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0][j] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, impl_->scene, &ctx, &rh);
    bool anyBack = false;
    for (int j = 0; j < n; ++j) {
      RayHit& h = hits[start + j];
      if (rh.hit.geomID[j] != RTC_INVALID_GEOMETRY_ID) {
        h.triangle = rh.hit.primID[j];
        h.t = rh.ray.tfar[j];
        h.b1 = rh.hit.u[j];
        h.b2 = rh.hit.v[j];
        // The coincident-face rule: the back-facing hits look again, for
        // front faces only, in [t, t (1 + tolerance)] (from a hair before t,
        // as in preferFrontFace).
        const bool back = backFacing(h.triangle, dirs[start + j]);
        valid[j] = back ? -1 : 0;
        if (back) {
          rh.ray.tnear[j] = std::max(tnear, h.t * (1.0f - kCoincidentFaceTolerance));
          rh.ray.tfar[j] = h.t * (1.0f + kCoincidentFaceTolerance);
          rh.hit.geomID[j] = RTC_INVALID_GEOMETRY_ID;
          anyBack = true;
        }
      } else {
        h = RayHit{};
        valid[j] = 0;
      }
    }
    if (!anyBack) continue;
    FrontFacesOnly front;
    initFrontFacesOnly(front, scene_);
    rtcIntersect16(valid, impl_->scene, &front.context, &rh);
    for (int j = 0; j < n; ++j) {
      if (valid[j] == 0 || rh.hit.geomID[j] == RTC_INVALID_GEOMETRY_ID) continue;
      RayHit& h = hits[start + j];
      h.triangle = rh.hit.primID[j];
      h.t = rh.ray.tfar[j];
      h.b1 = rh.hit.u[j];
      h.b2 = rh.hit.v[j];
    }
  }
}

}  // namespace gspm
