// fuzz_obj.cpp: OBJ files (common/obj_loader.h) from arbitrary bytes, written to a file of the
// harness's own (the loader reads files, as the program does).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "common/obj_loader.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/rayster-fuzz-obj-" + std::to_string(getpid()) + ".obj";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  rayster::fuzz::expect_clean([&] { (void)rayster::load_obj(path); });
  return 0;
}
