// Luster's octahedral normal decode (NormalEncoding::Octahedral, Cigolle et al. 2014), as the
// library reads it: one definition for the shaders, the CPU reference, the engine and the tests.
// Compiles as C++ and as GLSL (include it with GL_GOOGLE_include_directive and -I<luster>/include).
// sign(0) is taken as +1. The result is NOT normalised: the slope n_x / n_z the library needs does
// not depend on the length.
#ifndef LUSTER_OCTAHEDRAL_H
#define LUSTER_OCTAHEDRAL_H

#ifdef __cplusplus
#include <cmath>
namespace luster::octahedral {
#define LUSTER_OCT_FN inline
#define LUSTER_OCT_OUT(T) T&
inline float abs(float x) { return std::fabs(x); }
#else
#define LUSTER_OCT_FN
#define LUSTER_OCT_OUT(T) out T
#endif

LUSTER_OCT_FN void luster_decode_octahedral(float ex, float ey, LUSTER_OCT_OUT(float) x, LUSTER_OCT_OUT(float) y,
                                            LUSTER_OCT_OUT(float) z) {
  x = ex;
  y = ey;
  z = 1.0f - abs(ex) - abs(ey);
  if (z < 0.0f) {
    x = (1.0f - abs(ey)) * (ex >= 0.0f ? 1.0f : -1.0f);
    y = (1.0f - abs(ex)) * (ey >= 0.0f ? 1.0f : -1.0f);
  }
}

#undef LUSTER_OCT_FN
#undef LUSTER_OCT_OUT
#ifdef __cplusplus
}  // namespace luster::octahedral
#endif

#endif  // LUSTER_OCTAHEDRAL_H
