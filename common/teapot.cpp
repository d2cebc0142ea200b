// teapot.cpp: the Utah teapot from Martin Newell's 1975 Bezier patch data.
//
// The data below is the classic public-domain set: 32 bicubic Bezier patches (rim, body,
// handle, spout, lid, and the bottom that was added to Newell's original 28 patches later),
// each given as 16 one-based indices into a list of 306 control points, z up. It is data,
// copied as published; only the evaluation and the change of axes are Rayster's.
#include "common/teapot.h"

#include <array>
#include <cmath>

namespace rayster {

namespace {

// --- The published data ----------------------------------------------------------------------

// Control point indices, one-based as published. Row-major: index 4 * i + j is control point
// P[i][j], i along the patch parameter u, j along v.
// clang-format off
constexpr int kPatches[kTeapotPatchCount][16] = {
    // rim
    {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16},
    {4, 17, 18, 19, 8, 20, 21, 22, 12, 23, 24, 25, 16, 26, 27, 28},
    {19, 29, 30, 31, 22, 32, 33, 34, 25, 35, 36, 37, 28, 38, 39, 40},
    {31, 41, 42, 1, 34, 43, 44, 5, 37, 45, 46, 9, 40, 47, 48, 13},
    // body, upper and lower
    {13, 14, 15, 16, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60},
    {16, 26, 27, 28, 52, 61, 62, 63, 56, 64, 65, 66, 60, 67, 68, 69},
    {28, 38, 39, 40, 63, 70, 71, 72, 66, 73, 74, 75, 69, 76, 77, 78},
    {40, 47, 48, 13, 72, 79, 80, 49, 75, 81, 82, 53, 78, 83, 84, 57},
    {57, 58, 59, 60, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96},
    {60, 67, 68, 69, 88, 97, 98, 99, 92, 100, 101, 102, 96, 103, 104, 105},
    {69, 76, 77, 78, 99, 106, 107, 108, 102, 109, 110, 111, 105, 112, 113, 114},
    {78, 83, 84, 57, 108, 115, 116, 85, 111, 117, 118, 89, 114, 119, 120, 93},
    // handle
    {121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135, 136},
    {124, 137, 138, 121, 128, 139, 140, 125, 132, 141, 142, 129, 136, 143, 144, 133},
    {133, 134, 135, 136, 145, 146, 147, 148, 149, 150, 151, 152, 69, 153, 154, 155},
    {136, 143, 144, 133, 148, 156, 157, 145, 152, 158, 159, 149, 155, 160, 161, 69},
    // spout
    {162, 163, 164, 165, 166, 167, 168, 169, 170, 171, 172, 173, 174, 175, 176, 177},
    {165, 178, 179, 162, 169, 180, 181, 166, 173, 182, 183, 170, 177, 184, 185, 174},
    {174, 175, 176, 177, 186, 187, 188, 189, 190, 191, 192, 193, 194, 195, 196, 197},
    {177, 184, 185, 174, 189, 198, 199, 186, 193, 200, 201, 190, 197, 202, 203, 194},
    // lid: the knob (its first row collapses to the point on top) and the lid proper
    {204, 204, 204, 204, 207, 208, 209, 210, 211, 211, 211, 211, 212, 213, 214, 215},
    {204, 204, 204, 204, 210, 217, 218, 219, 211, 211, 211, 211, 215, 220, 221, 222},
    {204, 204, 204, 204, 219, 224, 225, 226, 211, 211, 211, 211, 222, 227, 228, 229},
    {204, 204, 204, 204, 226, 230, 231, 207, 211, 211, 211, 211, 229, 232, 233, 212},
    {212, 213, 214, 215, 234, 235, 236, 237, 238, 239, 240, 241, 242, 243, 244, 245},
    {215, 220, 221, 222, 237, 246, 247, 248, 241, 249, 250, 251, 245, 252, 253, 254},
    {222, 227, 228, 229, 248, 255, 256, 257, 251, 258, 259, 260, 254, 261, 262, 263},
    {229, 232, 233, 212, 257, 264, 265, 234, 260, 266, 267, 238, 263, 268, 269, 242},
    // bottom (its first row collapses to the centre of the base)
    {270, 270, 270, 270, 279, 280, 281, 282, 275, 276, 277, 278, 271, 272, 273, 274},
    {270, 270, 270, 270, 282, 289, 290, 291, 278, 286, 287, 288, 274, 283, 284, 285},
    {270, 270, 270, 270, 291, 298, 299, 300, 288, 295, 296, 297, 285, 292, 293, 294},
    {270, 270, 270, 270, 300, 305, 306, 279, 297, 303, 304, 275, 294, 301, 302, 271},
};

// The 306 control points (x, y, z), z up, spout toward +x. Points 205, 206, 216 and 223
// (one-based) are in the published list but no patch uses them.
constexpr double kPoints[kTeapotPointCount][3] = {
    {1.4, 0.0, 2.4}, {1.4, -0.784, 2.4}, {0.784, -1.4, 2.4}, {0.0, -1.4, 2.4},
    {1.3375, 0.0, 2.53125}, {1.3375, -0.749, 2.53125}, {0.749, -1.3375, 2.53125},
    {0.0, -1.3375, 2.53125}, {1.4375, 0.0, 2.53125}, {1.4375, -0.805, 2.53125},
    {0.805, -1.4375, 2.53125}, {0.0, -1.4375, 2.53125}, {1.5, 0.0, 2.4}, {1.5, -0.84, 2.4},
    {0.84, -1.5, 2.4}, {0.0, -1.5, 2.4}, {-0.784, -1.4, 2.4}, {-1.4, -0.784, 2.4},
    {-1.4, 0.0, 2.4}, {-0.749, -1.3375, 2.53125}, {-1.3375, -0.749, 2.53125},
    {-1.3375, 0.0, 2.53125}, {-0.805, -1.4375, 2.53125}, {-1.4375, -0.805, 2.53125},
    {-1.4375, 0.0, 2.53125}, {-0.84, -1.5, 2.4}, {-1.5, -0.84, 2.4}, {-1.5, 0.0, 2.4},
    {-1.4, 0.784, 2.4}, {-0.784, 1.4, 2.4}, {0.0, 1.4, 2.4}, {-1.3375, 0.749, 2.53125},
    {-0.749, 1.3375, 2.53125}, {0.0, 1.3375, 2.53125}, {-1.4375, 0.805, 2.53125},
    {-0.805, 1.4375, 2.53125}, {0.0, 1.4375, 2.53125}, {-1.5, 0.84, 2.4}, {-0.84, 1.5, 2.4},
    {0.0, 1.5, 2.4}, {0.784, 1.4, 2.4}, {1.4, 0.784, 2.4}, {0.749, 1.3375, 2.53125},
    {1.3375, 0.749, 2.53125}, {0.805, 1.4375, 2.53125}, {1.4375, 0.805, 2.53125},
    {0.84, 1.5, 2.4}, {1.5, 0.84, 2.4}, {1.75, 0.0, 1.875}, {1.75, -0.98, 1.875},
    {0.98, -1.75, 1.875}, {0.0, -1.75, 1.875}, {2.0, 0.0, 1.35}, {2.0, -1.12, 1.35},
    {1.12, -2.0, 1.35}, {0.0, -2.0, 1.35}, {2.0, 0.0, 0.9}, {2.0, -1.12, 0.9},
    {1.12, -2.0, 0.9}, {0.0, -2.0, 0.9}, {-0.98, -1.75, 1.875}, {-1.75, -0.98, 1.875},
    {-1.75, 0.0, 1.875}, {-1.12, -2.0, 1.35}, {-2.0, -1.12, 1.35}, {-2.0, 0.0, 1.35},
    {-1.12, -2.0, 0.9}, {-2.0, -1.12, 0.9}, {-2.0, 0.0, 0.9}, {-1.75, 0.98, 1.875},
    {-0.98, 1.75, 1.875}, {0.0, 1.75, 1.875}, {-2.0, 1.12, 1.35}, {-1.12, 2.0, 1.35},
    {0.0, 2.0, 1.35}, {-2.0, 1.12, 0.9}, {-1.12, 2.0, 0.9}, {0.0, 2.0, 0.9},
    {0.98, 1.75, 1.875}, {1.75, 0.98, 1.875}, {1.12, 2.0, 1.35}, {2.0, 1.12, 1.35},
    {1.12, 2.0, 0.9}, {2.0, 1.12, 0.9}, {2.0, 0.0, 0.45}, {2.0, -1.12, 0.45},
    {1.12, -2.0, 0.45}, {0.0, -2.0, 0.45}, {1.5, 0.0, 0.225}, {1.5, -0.84, 0.225},
    {0.84, -1.5, 0.225}, {0.0, -1.5, 0.225}, {1.5, 0.0, 0.15}, {1.5, -0.84, 0.15},
    {0.84, -1.5, 0.15}, {0.0, -1.5, 0.15}, {-1.12, -2.0, 0.45}, {-2.0, -1.12, 0.45},
    {-2.0, 0.0, 0.45}, {-0.84, -1.5, 0.225}, {-1.5, -0.84, 0.225}, {-1.5, 0.0, 0.225},
    {-0.84, -1.5, 0.15}, {-1.5, -0.84, 0.15}, {-1.5, 0.0, 0.15}, {-2.0, 1.12, 0.45},
    {-1.12, 2.0, 0.45}, {0.0, 2.0, 0.45}, {-1.5, 0.84, 0.225}, {-0.84, 1.5, 0.225},
    {0.0, 1.5, 0.225}, {-1.5, 0.84, 0.15}, {-0.84, 1.5, 0.15}, {0.0, 1.5, 0.15},
    {1.12, 2.0, 0.45}, {2.0, 1.12, 0.45}, {0.84, 1.5, 0.225}, {1.5, 0.84, 0.225},
    {0.84, 1.5, 0.15}, {1.5, 0.84, 0.15}, {-1.6, 0.0, 2.025}, {-1.6, -0.3, 2.025},
    {-1.5, -0.3, 2.25}, {-1.5, 0.0, 2.25}, {-2.3, 0.0, 2.025}, {-2.3, -0.3, 2.025},
    {-2.5, -0.3, 2.25}, {-2.5, 0.0, 2.25}, {-2.7, 0.0, 2.025}, {-2.7, -0.3, 2.025},
    {-3.0, -0.3, 2.25}, {-3.0, 0.0, 2.25}, {-2.7, 0.0, 1.8}, {-2.7, -0.3, 1.8},
    {-3.0, -0.3, 1.8}, {-3.0, 0.0, 1.8}, {-1.5, 0.3, 2.25}, {-1.6, 0.3, 2.025},
    {-2.5, 0.3, 2.25}, {-2.3, 0.3, 2.025}, {-3.0, 0.3, 2.25}, {-2.7, 0.3, 2.025},
    {-3.0, 0.3, 1.8}, {-2.7, 0.3, 1.8}, {-2.7, 0.0, 1.575}, {-2.7, -0.3, 1.575},
    {-3.0, -0.3, 1.35}, {-3.0, 0.0, 1.35}, {-2.5, 0.0, 1.125}, {-2.5, -0.3, 1.125},
    {-2.65, -0.3, 0.9375}, {-2.65, 0.0, 0.9375}, {-2.0, -0.3, 0.9}, {-1.9, -0.3, 0.6},
    {-1.9, 0.0, 0.6}, {-3.0, 0.3, 1.35}, {-2.7, 0.3, 1.575}, {-2.65, 0.3, 0.9375},
    {-2.5, 0.3, 1.125}, {-1.9, 0.3, 0.6}, {-2.0, 0.3, 0.9}, {1.7, 0.0, 1.425},
    {1.7, -0.66, 1.425}, {1.7, -0.66, 0.6}, {1.7, 0.0, 0.6}, {2.6, 0.0, 1.425},
    {2.6, -0.66, 1.425}, {3.1, -0.66, 0.825}, {3.1, 0.0, 0.825}, {2.3, 0.0, 2.1},
    {2.3, -0.25, 2.1}, {2.4, -0.25, 2.025}, {2.4, 0.0, 2.025}, {2.7, 0.0, 2.4},
    {2.7, -0.25, 2.4}, {3.3, -0.25, 2.4}, {3.3, 0.0, 2.4}, {1.7, 0.66, 0.6},
    {1.7, 0.66, 1.425}, {3.1, 0.66, 0.825}, {2.6, 0.66, 1.425}, {2.4, 0.25, 2.025},
    {2.3, 0.25, 2.1}, {3.3, 0.25, 2.4}, {2.7, 0.25, 2.4}, {2.8, 0.0, 2.475},
    {2.8, -0.25, 2.475}, {3.525, -0.25, 2.49375}, {3.525, 0.0, 2.49375}, {2.9, 0.0, 2.475},
    {2.9, -0.15, 2.475}, {3.45, -0.15, 2.5125}, {3.45, 0.0, 2.5125}, {2.8, 0.0, 2.4},
    {2.8, -0.15, 2.4}, {3.2, -0.15, 2.4}, {3.2, 0.0, 2.4}, {3.525, 0.25, 2.49375},
    {2.8, 0.25, 2.475}, {3.45, 0.15, 2.5125}, {2.9, 0.15, 2.475}, {3.2, 0.15, 2.4},
    {2.8, 0.15, 2.4}, {0.0, 0.0, 3.15}, {0.0, -0.002, 3.15}, {0.002, 0.0, 3.15},
    {0.8, 0.0, 3.15}, {0.8, -0.45, 3.15}, {0.45, -0.8, 3.15}, {0.0, -0.8, 3.15},
    {0.0, 0.0, 2.85}, {0.2, 0.0, 2.7}, {0.2, -0.112, 2.7}, {0.112, -0.2, 2.7},
    {0.0, -0.2, 2.7}, {-0.002, 0.0, 3.15}, {-0.45, -0.8, 3.15}, {-0.8, -0.45, 3.15},
    {-0.8, 0.0, 3.15}, {-0.112, -0.2, 2.7}, {-0.2, -0.112, 2.7}, {-0.2, 0.0, 2.7},
    {0.0, 0.002, 3.15}, {-0.8, 0.45, 3.15}, {-0.45, 0.8, 3.15}, {0.0, 0.8, 3.15},
    {-0.2, 0.112, 2.7}, {-0.112, 0.2, 2.7}, {0.0, 0.2, 2.7}, {0.45, 0.8, 3.15},
    {0.8, 0.45, 3.15}, {0.112, 0.2, 2.7}, {0.2, 0.112, 2.7}, {0.4, 0.0, 2.55},
    {0.4, -0.224, 2.55}, {0.224, -0.4, 2.55}, {0.0, -0.4, 2.55}, {1.3, 0.0, 2.55},
    {1.3, -0.728, 2.55}, {0.728, -1.3, 2.55}, {0.0, -1.3, 2.55}, {1.3, 0.0, 2.4},
    {1.3, -0.728, 2.4}, {0.728, -1.3, 2.4}, {0.0, -1.3, 2.4}, {-0.224, -0.4, 2.55},
    {-0.4, -0.224, 2.55}, {-0.4, 0.0, 2.55}, {-0.728, -1.3, 2.55}, {-1.3, -0.728, 2.55},
    {-1.3, 0.0, 2.55}, {-0.728, -1.3, 2.4}, {-1.3, -0.728, 2.4}, {-1.3, 0.0, 2.4},
    {-0.4, 0.224, 2.55}, {-0.224, 0.4, 2.55}, {0.0, 0.4, 2.55}, {-1.3, 0.728, 2.55},
    {-0.728, 1.3, 2.55}, {0.0, 1.3, 2.55}, {-1.3, 0.728, 2.4}, {-0.728, 1.3, 2.4},
    {0.0, 1.3, 2.4}, {0.224, 0.4, 2.55}, {0.4, 0.224, 2.55}, {0.728, 1.3, 2.55},
    {1.3, 0.728, 2.55}, {0.728, 1.3, 2.4}, {1.3, 0.728, 2.4}, {0.0, 0.0, 0.0},
    {1.5, 0.0, 0.15}, {1.5, 0.84, 0.15}, {0.84, 1.5, 0.15}, {0.0, 1.5, 0.15},
    {1.5, 0.0, 0.075}, {1.5, 0.84, 0.075}, {0.84, 1.5, 0.075}, {0.0, 1.5, 0.075},
    {1.425, 0.0, 0.0}, {1.425, 0.798, 0.0}, {0.798, 1.425, 0.0}, {0.0, 1.425, 0.0},
    {-0.84, 1.5, 0.15}, {-1.5, 0.84, 0.15}, {-1.5, 0.0, 0.15}, {-0.84, 1.5, 0.075},
    {-1.5, 0.84, 0.075}, {-1.5, 0.0, 0.075}, {-0.798, 1.425, 0.0}, {-1.425, 0.798, 0.0},
    {-1.425, 0.0, 0.0}, {-1.5, -0.84, 0.15}, {-0.84, -1.5, 0.15}, {0.0, -1.5, 0.15},
    {-1.5, -0.84, 0.075}, {-0.84, -1.5, 0.075}, {0.0, -1.5, 0.075}, {-1.425, -0.798, 0.0},
    {-0.798, -1.425, 0.0}, {0.0, -1.425, 0.0}, {0.84, -1.5, 0.15}, {1.5, -0.84, 0.15},
    {0.84, -1.5, 0.075}, {1.5, -0.84, 0.075}, {0.798, -1.425, 0.0}, {1.425, -0.798, 0.0},
};
// clang-format on

// --- Bicubic Bezier evaluation -------------------------------------------------------------------
//
// Evaluated in double, then rounded to float once, so that what a patch edge yields depends only
// on the four control points of that edge: two patches that share an edge share its points
// bit for bit.

using dvec3 = glm::dvec3;

struct Bernstein {
  double b[4];   // B_k(t) = C(3,k) t^k (1-t)^(3-k)
  double db[4];  // d/dt B_k(t)
};

Bernstein bernstein(double t) {
  const double s = 1.0 - t;
  return {{s * s * s, 3.0 * s * s * t, 3.0 * s * t * t, t * t * t},
          {-3.0 * s * s, 3.0 * s * s - 6.0 * s * t, 6.0 * s * t - 3.0 * t * t, 3.0 * t * t}};
}

// A cubic Bezier curve through four points. A curve whose control points all coincide is that
// one point exactly (the weights sum to 1 only up to rounding), so a patch edge that collapses
// to a point -- the top of the lid knob, the centre of the bottom -- is one position, not many
// nearly equal ones.
dvec3 curve(const double (&w)[4], const dvec3 (&q)[4]) {
  if (q[0] == q[1] && q[1] == q[2] && q[2] == q[3]) return q[0];
  return w[0] * q[0] + w[1] * q[1] + w[2] * q[2] + w[3] * q[3];
}
dvec3 curve_derivative(const double (&dw)[4], const dvec3 (&q)[4]) {
  if (q[0] == q[1] && q[1] == q[2] && q[2] == q[3]) return dvec3(0.0);
  return dw[0] * q[0] + dw[1] * q[1] + dw[2] * q[2] + dw[3] * q[3];
}

struct PatchSample {
  dvec3 p;    // the point
  dvec3 du;   // dp/du
  dvec3 dv;   // dp/dv
  dvec3 duv;  // d2p/dudv, for the normal where dp/dv vanishes (a collapsed edge)
};

struct Patch {
  dvec3 cp[4][4];  // cp[i][j]: i along u, j along v
};

Patch patch(int index) {
  Patch result;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      const double* xyz = kPoints[kPatches[index][4 * i + j] - 1];
      result.cp[i][j] = dvec3(xyz[0], xyz[1], xyz[2]);
    }
  }
  return result;
}

// Rows first (along v), then the column of row results (along u), as a tensor product.
PatchSample evaluate(const Patch& patch, double u, double v) {
  const Bernstein bu = bernstein(u);
  const Bernstein bv = bernstein(v);
  dvec3 row[4], row_dv[4];
  for (int i = 0; i < 4; ++i) {
    row[i] = curve(bv.b, patch.cp[i]);
    row_dv[i] = curve_derivative(bv.db, patch.cp[i]);
  }
  return {curve(bu.b, row), curve_derivative(bu.db, row), curve(bu.b, row_dv),
          curve_derivative(bu.db, row_dv)};
}

// --- Normals -------------------------------------------------------------------------------------
//
// The data's patches are all parameterised so that dp/dv x dp/du points out of the pot.
// Where a patch edge collapses to a point (u = 0 on the lid knob and the bottom), dp/dv is zero
// there; near the edge dp/dv ~ u * d2p/dudv, so the limit normal is d2p/dudv x dp/du. Where the
// derivatives are parallel for any other reason, the normal of a sample a little inside the
// patch stands in. The result is always unit length and finite.

bool tiny_relative_to(const dvec3& a, const dvec3& b) {
  return glm::length(a) <= 1e-7 * glm::length(b);
}

dvec3 outward_normal(const Patch& patch, double u, double v) {
  const PatchSample s = evaluate(patch, u, v);
  dvec3 n = glm::cross(s.dv, s.du);
  if (tiny_relative_to(s.dv, s.du)) {
    // Collapsed u-edge: dp/dv ~ (u - u_edge) * d2p/dudv.
    n = glm::cross(s.duv, s.du) * (u < 0.5 ? 1.0 : -1.0);
  } else if (tiny_relative_to(s.du, s.dv)) {
    // Collapsed v-edge: dp/du ~ (v - v_edge) * d2p/dudv.
    n = glm::cross(s.dv, s.duv) * (v < 0.5 ? 1.0 : -1.0);
  }
  const double scale = glm::length(s.du) * glm::length(s.dv) + glm::dot(s.duv, s.duv);
  if (!(glm::length(n) > 1e-9 * scale)) {
    // A cusp: take the normal just inside the patch.
    const double step = 1e-3;
    const PatchSample near =
        evaluate(patch, u < 0.5 ? u + step : u - step, v < 0.5 ? v + step : v - step);
    n = glm::cross(near.dv, near.du);
  }
  const double length = glm::length(n);
  if (!(length > 0.0) || !std::isfinite(length)) return dvec3(0.0, 0.0, 1.0);
  return n / length;
}

// Newell's data is z up; Rayster's world is y up. (x, y, z) -> (x, z, -y) is a rotation about x
// (so the winding stays outward) that keeps the spout on +x. "+ 0.0f" turns -0 into +0.
vec3 to_y_up(const dvec3& d) {
  return vec3(float(d.x) + 0.0f, float(d.z) + 0.0f, float(-d.y) + 0.0f);
}

}  // namespace

// Vertices: patch by patch in data order (0-3 rim, 4-11 body, 12-15 handle, 16-19 spout,
// 20-27 lid, 28-31 bottom); in each patch (n+1)^2 samples at u = a/n, v = b/n, a outer, b inner:
// vertex index = patch * (n+1)^2 + a * (n+1) + b. Texture coordinates (s, t) = (1 - v, 1 - u),
// so the image is not mirrored seen from outside and t runs up the body.
// Triangles (primID): patch by patch, cell (a, b) with a outer, b inner, two triangles per cell:
// (a,b) (a,b+1) (a+1,b+1), then (a,b) (a+1,b+1) (a+1,b). A triangle of exactly zero area is left
// out: the first one of each cell in row a = 0 of the 4 lid-knob patches and the 4 bottom
// patches, whose u = 0 edge is a single point. That makes 2 n^2 per patch, less n in those
// 8 patches: 64 n^2 - 8 n triangles in all. (With n = 1 the two spout-tip patches, whose four
// corners lie on one line, are flat too and are left out: 52 triangles.)
Mesh tessellate_teapot(float size, int subdivisions) {
  const int n = subdivisions;
  const std::size_t samples = std::size_t(n + 1) * std::size_t(n + 1);
  Mesh mesh;
  mesh.positions.reserve(kTeapotPatchCount * samples);
  mesh.normals.reserve(kTeapotPatchCount * samples);
  mesh.texcoords.reserve(kTeapotPatchCount * samples);
  mesh.triangles.reserve(std::size_t(kTeapotPatchCount) * 2 * std::size_t(n) * std::size_t(n));

  // Dividing by the data height first makes the lid knob land on exactly `size`.
  const auto scaled = [size](const dvec3& p_data) {
    const vec3 p = to_y_up(p_data);
    return (p / kTeapotDataHeight) * size;
  };

  for (int index = 0; index < kTeapotPatchCount; ++index) {
    const Patch pt = patch(index);
    const unsigned base = unsigned(mesh.positions.size());
    for (int a = 0; a <= n; ++a) {
      const double u = double(a) / n;
      for (int b = 0; b <= n; ++b) {
        const double v = double(b) / n;
        mesh.positions.push_back(scaled(evaluate(pt, u, v).p));
        mesh.normals.push_back(glm::normalize(to_y_up(outward_normal(pt, u, v))));
        mesh.texcoords.push_back(vec2(float(1.0 - v), float(1.0 - u)));
      }
    }
    const auto at = [base, n](int a, int b) { return base + unsigned(a * (n + 1) + b); };
    // Zero area exactly: two corners at one position, or three on a line.
    const auto add_unless_flat = [&mesh](unsigned i0, unsigned i1, unsigned i2) {
      const vec3& p0 = mesh.positions[i0];
      const vec3 area = glm::cross(mesh.positions[i1] - p0, mesh.positions[i2] - p0);
      if (area == vec3(0.0f)) return;
      mesh.triangles.push_back(uvec3(i0, i1, i2));
    };
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        add_unless_flat(at(a, b), at(a, b + 1), at(a + 1, b + 1));
        add_unless_flat(at(a, b), at(a + 1, b + 1), at(a + 1, b));
      }
    }
  }
  return mesh;
}

}  // namespace rayster
