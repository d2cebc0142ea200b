// fuzz_ray.cpp: Trace-project .ray scenes (common/ray_loader.h) from arbitrary bytes, through
// parse_scene as the program reads them (it recognises the first token SBT-raytracer).
#include <cstdint>
#include <string>

#include "common/scene_loader.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  rayster::fuzz::expect_clean([&] { (void)rayster::parse_scene(text, "fuzz/scene.ray"); });
  return 0;
}
