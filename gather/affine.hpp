// value = a A + b B + c in a line family's (across, along) coordinates: a
// projected polygon's depth w, or the side of a quad's diagonal.
#pragma once

namespace gspm {

template <typename Real>
struct Affine {
  Real a, b, c;
};

}  // namespace gspm
