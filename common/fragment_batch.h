// fragment_batch.h: a run of fragments of one object in structure-of-arrays form, the shape in
// which the fragment stage runs a shader program over many pixels at once. One array per
// component, so that "for each fragment: N <- normalize(n_e^p)" is a loop over arrays, run
// several fragments at once (docs/performance.md).
//
// The single-fragment form (shader_program.h's FragmentIn/FragmentOut) is what --explain and
// the tests read; the batch is the same program's inputs and outputs, many at a time.
#pragma once

#include <cstdint>

#include "common/hit.h"
#include "common/vertex_stage.h"

namespace rayster {

inline constexpr int kBatchSize = 256;  // fragments shaded together

// Which varyings a program reads (GLSL's "active" varyings): the fragment stage interpolates
// only these.
struct VaryingsRead {
  bool p_eye = false, n_eye = false, uv = false, color = false, color_back = false;
  bool facing = false;  // which side of its triangle a fragment is on (two-sided lighting)
};

struct FragmentBatch {
  const ShadedObject* object = nullptr;  // every fragment of the batch is of this object
  int count = 0;
  bool normal_aov = true;  // out_n is written to the N AOV; false: programs may skip it

  // Where each fragment goes and what visibility found there.
  alignas(64) std::uint32_t pixel[kBatchSize];  // where it goes (FramebufferTile::index)
  alignas(64) std::int32_t prim[kBatchSize];    // primID
  alignas(64) std::int32_t front[kBatchSize];   // 1: the triangle faces the eye (1 when unread)

  // The interpolated varyings (the seed's "^p"), component by component.
  alignas(64) float p_eye[3][kBatchSize];
  alignas(64) float n_eye[3][kBatchSize];
  alignas(64) float uv[2][kBatchSize];
  alignas(64) float color[4][kBatchSize];
  alignas(64) float color_back[4][kBatchSize];

  // What the fragment shader writes: the colour and the shading normal (the N AOV).
  alignas(64) float out_color[4][kBatchSize];
  alignas(64) float out_n[3][kBatchSize];

  bool full() const { return count == kBatchSize; }
};

}  // namespace rayster
