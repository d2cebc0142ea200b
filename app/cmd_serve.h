// cmd_serve.h: `rayster serve`, the classroom viewer's server (app/cmd_serve.cpp; docs/viewer.md).
//
// The page (app/web/, compiled in) asks a small JSON API; every answer is computed in-process
// by the same library functions the command line calls (the renderers, compare and its maps,
// both --explain's), never by running the program:
//
//   GET  /                 the page; /app.js, /style.css its module and style sheet
//   GET  /api/scenes       the scenes served (by id), their editable values, the mutations
//   POST /api/render       both renders, the classes and the difference maps (PNG, base64)
//   POST /api/explain      both explanations of one pixel (as --explain X,Y --json prints),
//                          and the ray caster's in warped space (raycast --warped)
//   POST /api/side         the side view: the camera, the frustum, each triangle's section
//                          with the plane of the pixel's column, the pixel's ray, its crossings
//   POST /api/step         one step of either algorithm (as raster/raycast --steps computes
//                          it; the ray caster also pixel by pixel), and at the last step
//                          whether the image is the render's
//   POST /api/counters     what each renderer did (--path reference --counters --json)
//   POST /api/gl           real OpenGL's image (as `rayster gl`), when the build has it
//
// A request names a scene by its listed id, never by a path. Bad input is a 4xx with the
// command line's one-line message ({"error": "..."}); more renders than the pool holds get a
// 503 with Retry-After.
#pragma once

#include <cstddef>

namespace rayster::app {

// The limits of one request (docs/viewer.md, "Limits").
inline constexpr std::size_t kServeMaxBody = 64 * 1024;  // bytes of a request body
inline constexpr int kServeMaxSide = 2048;               // image width or height
inline constexpr long long kServeMaxPixels = 1600 * 1200;
inline constexpr std::size_t kServeMaxTriangles = 4'000'000;  // after the edits
inline constexpr std::size_t kServeMaxEdits = 64;             // --set edits per request

}  // namespace rayster::app
