// fuzz_scene_json.cpp: scene files (common/scene_loader.h) from arbitrary bytes. A scene that
// loads must have finite matrices and a camera whose values are finite.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "common/scene_loader.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  rayster::fuzz::expect_clean([&] { (void)rayster::parse_scene(text, "fuzz/scene.json"); });
  return 0;
}
