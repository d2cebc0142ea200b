// fuzz_set.cpp: `--set POINTER=VALUE` edits (common/scene_overrides.h) from arbitrary bytes.
// Each line of the input is one --set argument, as the command line would pass it; the edits
// are parsed with parse_overrides and applied, through the loader, to the built-in default
// scene and to a small fixed scene (a spotlight and a sphere, cheap to build), exactly as
// load_scene_with_overrides does for `rayster raster --set ...`.
#include <cstdint>
#include <string>
#include <vector>

#include "common/scene_overrides.h"
#include "fuzz/fuzz_support.h"

namespace {

// Small on purpose: every input loads it, so it must not cost a tessellated teapot.
constexpr const char* kSmallScene = R"({
  "image": { "width": 32, "height": 24 },
  "camera": { "eye": [0, 1, 4], "center": [0, 0, 0], "up": [0, 1, 0],
              "fovy": 45, "near": 0.1, "far": 20 },
  "lights": [
    { "position": [1, 1, 1, 0], "diffuse": [1, 1, 1, 1] },
    { "position": [0, 3, 0, 1], "spot_direction": [0, -1, 0], "spot_cutoff": 30,
      "spot_exponent": 4 }
  ],
  "materials": { "grey": { "diffuse": [0.5, 0.5, 0.5, 1], "shininess": 20 } },
  "objects": [
    { "name": "ball", "material": "grey",
      "shape": { "type": "sphere", "radius": 1, "slices": 8, "stacks": 4 },
      "transform": [ { "translate": [0, 0.5, 0] } ] }
  ]
})";

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      if (start < text.size()) lines.push_back(text.substr(start));
      break;
    }
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::vector<std::string> args = lines_of(text);
  std::vector<rayster::SceneOverride> overrides;
  bool parsed = false;
  rayster::fuzz::expect_clean([&] {
    overrides = rayster::parse_overrides(args);
    parsed = true;
  });
  if (!parsed) return 0;
  rayster::fuzz::expect_clean([&] { (void)rayster::load_scene_with_overrides("", overrides); });
  rayster::fuzz::expect_clean([&] {
    (void)rayster::scene_from_document(nlohmann::json::parse(kSmallScene), overrides,
                                       "fuzz/scene.json");
  });
  return 0;
}
