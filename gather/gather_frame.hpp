// Where a final gather looks from: the origin o = x + offset n shared by the
// projection and the ray gather (DESIGN.md 2), and the tangent frame turned
// by a random angle about n for each gather point (paper section 5).
#pragma once

#include "engine/math.hpp"
#include "engine/rng.hpp"

namespace gspm {

struct GatherFrame {
  Vec3 origin{0.0f};  // o = x + offset n
  Frame frame;        // (t, b, n); n is the unit normal the gather is around

  // x on a surface with unit normal n (the side to gather from), lifted by
  // `offset` (the triangle's Scene::surfaceOffset, engine/ray_offset.hpp),
  // frame turned by phi about n.
  static GatherFrame at(const Vec3& x, const Vec3& n, float offset, float phi) {
    GatherFrame g;
    g.origin = x + offset * n;
    g.frame = Frame::fromNormal(n).rotated(phi);
    return g;
  }
  // The same with phi drawn from the caller's stream (the pixel's seed).
  static GatherFrame at(const Vec3& x, const Vec3& n, float offset, Rng& rng) {
    return at(x, n, offset, 2.0f * kPi * rng.uniform());
  }

  // World direction of gradient-space sample (u, v), not normalised: a ray
  // along it reaches the hit at t = h, its height above the tangent plane.
  Vec3 direction(const Vec2& uv) const { return uv.x * frame.t + uv.y * frame.b + frame.n; }
  // The hit point y = o + h (u t + v b + n).
  Vec3 hitPoint(const Vec2& uv, float height) const { return origin + height * direction(uv); }
};

}  // namespace gspm
