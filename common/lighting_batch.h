// lighting_batch.h: the OpenGL lighting model (lighting.h) over a batch of points at once, for
// the render path: the fragment stage (Phong) and the vertex stage (Gouraud, per vertex).
#pragma once

#include <span>

#include "common/lighting.h"

namespace rayster {

// Component arrays of `count` points: xyz[0][i], xyz[1][i], xyz[2][i].
struct Vec3Arrays {
  const float* x;
  const float* y;
  const float* z;
};
struct Vec4Out {
  float* r;
  float* g;
  float* b;
  float* a;
};

// color[i] <- shade_opengl(m, model, lights, p_eye[i], n_eye[i]) for i in [0, count): the same
// equation (lighting_equation.h), light by light over the whole batch (docs/performance.md).
// n_eye must be unit (or zero), as for shade_opengl.
void shade_opengl(const Material& m, const LightModel& model, std::span<const EyeLight> lights,
                  int count, Vec3Arrays p_eye, Vec3Arrays n_eye, Vec4Out color);

}  // namespace rayster
