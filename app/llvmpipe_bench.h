// llvmpipe_bench.h: measuring Mesa's llvmpipe (through `rayster bench gl`) at its best, each
// thread count in a fresh child process (docs/performance.md, "llvmpipe"):
//
//   LP_NUM_THREADS=N   llvmpipe takes its thread count from the environment when its screen is
//                      created, which OSMesa does once per process: one process per N.
//   GLIBC_TUNABLES     page faults are slow on these machines; told to keep freed memory
//                      (kGlibcTunables), llvmpipe runs 3-4x faster. glibc reads tunables at
//                      process start only, so the child gets them in its environment.
#pragma once

#include <string>

#include "app/bench_stats.h"

namespace rayster::app {

// Keep freed memory in the process: no trimming (1 GB threshold), grow the heap 256 MB at a
// time, mmap only blocks over 32 MB.
inline constexpr const char* kGlibcTunables =
    "glibc.malloc.trim_threshold=1000000000:glibc.malloc.top_pad=268435456:"
    "glibc.malloc.mmap_threshold=33554432";

struct LlvmpipeResult {
  int threads = 0;  // LP_NUM_THREADS
  Stats frame_ms;   // clear + every object drawn + glFinish, min and median
  std::string renderer, version;
  std::string tunables;  // GLIBC_TUNABLES as the child saw it ("" = none)
};

// Runs `rayster bench gl SCENE --in-process --json ...` as a child process of this program
// with LP_NUM_THREADS=threads and (when `tunables`) GLIBC_TUNABLES=kGlibcTunables, and reads
// its result. Throws std::runtime_error when the child fails.
LlvmpipeResult measure_llvmpipe(const std::string& scene, int threads, int repeats,
                                const std::string& shading, bool tunables = true);

}  // namespace rayster::app
