// transpose.h: 8 fragments' 8 floats each (one after the other, as a vertex's varyings are
// stored) turned into 8 arrays of 8 (one per float, as the fragment batch keeps them): the
// step from "array of structures" to "structure of arrays" that lets the fragment stage blend
// each fragment's own vertices (a few whole-vertex loads instead of one gather per float) and
// still hand the shader its arrays.
//
// Written with vector types and shuffles, so that each instruction-set version of the caller
// gets its own (docs/performance.md). tests/test_fragment_batch.cpp checks it element by element.
#pragma once

namespace rayster {

// out[k][at + j] <- in[8 j + k] for j, k in [0, 8): in is 8 rows of 8 floats, out holds 8
// arrays (any alignment). The classic three rounds: interleave pairs of rows, then pairs of
// pairs, then the two 4-float halves.
[[gnu::always_inline]] inline void transpose_8x8(const float* __restrict in,
                                                 float* const* __restrict out, int at) {
  using v8sf = float __attribute__((vector_size(32)));
  using v8si = int __attribute__((vector_size(32)));
  v8sf r[8];
  for (int j = 0; j < 8; ++j) __builtin_memcpy(&r[j], in + 8 * j, sizeof(v8sf));
  // Round 1: rows a, b -> (a0 b0 a1 b1 | a4 b4 a5 b5) and (a2 b2 a3 b3 | a6 b6 a7 b7).
  const v8si lo = {0, 8, 1, 9, 4, 12, 5, 13}, hi = {2, 10, 3, 11, 6, 14, 7, 15};
  v8sf t[8];
  for (int j = 0; j < 8; j += 2) {
    t[j] = __builtin_shuffle(r[j], r[j + 1], lo);
    t[j + 1] = __builtin_shuffle(r[j], r[j + 1], hi);
  }
  // Round 2: four rows a..d -> column c of them in each half: (a_c b_c c_c d_c | a_c+4 ...).
  const v8si even = {0, 1, 8, 9, 4, 5, 12, 13}, odd = {2, 3, 10, 11, 6, 7, 14, 15};
  v8sf u[8];
  for (int j = 0; j < 8; j += 4) {
    u[j] = __builtin_shuffle(t[j], t[j + 2], even);          // columns 0 and 4
    u[j + 1] = __builtin_shuffle(t[j], t[j + 2], odd);       // columns 1 and 5
    u[j + 2] = __builtin_shuffle(t[j + 1], t[j + 3], even);  // columns 2 and 6
    u[j + 3] = __builtin_shuffle(t[j + 1], t[j + 3], odd);   // columns 3 and 7
  }
  // Round 3: rows 0-3 and rows 4-7 of each column joined.
  const v8si first = {0, 1, 2, 3, 8, 9, 10, 11}, second = {4, 5, 6, 7, 12, 13, 14, 15};
  for (int k = 0; k < 4; ++k) {
    const v8sf column = __builtin_shuffle(u[k], u[4 + k], first);
    const v8sf column_4 = __builtin_shuffle(u[k], u[4 + k], second);
    __builtin_memcpy(out[k] + at, &column, sizeof(v8sf));
    __builtin_memcpy(out[k + 4] + at, &column_4, sizeof(v8sf));
  }
}

}  // namespace rayster
