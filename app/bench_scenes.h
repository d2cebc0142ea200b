// bench_scenes.h: the generated scenes the benchmarks render (docs/performance.md).
#pragma once

#include <string>
#include <vector>

#include "common/scene.h"

namespace rayster::app {

// Names:
//   "default"      the built-in default scene
//   "mesh-1k", "mesh-100k", "mesh-1m"
//                  closed meshes of about 1k / 100k / 1M triangles covering most of the image
//                  (a torus knot or a displaced sphere grid; Phong material, two lights)
//   "fill-1"       one screen-covering quad (2 triangles)
//   "fill-8"       8 overlapping screen-covering quads (8 layers of overdraw), back to front
//   "tiny-1m"      about 1M triangles of about a pixel each
// Every scene is 1280x720 unless the caller changes scene.image. Throws InputError for an
// unknown name (listing the known ones).
Scene bench_scene(const std::string& name);
std::vector<std::string> bench_scene_names();
// A benchmark scene by name, or else a scene file rendered at 1280x720 (what every
// `rayster bench` SCENE argument means). Throws InputError for neither.
Scene bench_scene_or_file(const std::string& name);

}  // namespace rayster::app
