// options.h: command-line options more than one subcommand takes, validated in one place.
//
// Paths: an empty one is refused, not taken for "not given" (no_empty_path).
//
// --memory-budget SIZE: the process's memory budget, set as it is parsed.
//
// --threads N (raycast, raster, gl, compare, serve, bench compare): refused outside
// [0, kMaxThreads] with one line; a count above the machine's cores is capped at the cores
// silently (docs/hardening.md, "Options"). The option applies the limit to the whole process
// as soon as it is parsed, before the command runs, so every parallel loop of the command
// (TBB's, Embree's) sees it; no command sets its own.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace rayster::app {

// The largest --threads accepted. TBB's own hard limit is max(256, 4 x cores).
inline constexpr int kMaxThreads = 256;

// Adds --threads N to `cmd`, stored in `threads` (0: one per core). When given, the value
// stored is the count used: capped at the cores, and applied by apply_thread_limit().
CLI::Option* add_threads_option(CLI::App& cmd, int& threads);

// The one place the process's thread limit is set: 0 lifts it (one thread per core), N > 0
// allows min(N, cores) threads. Returns the count in effect (the cores for 0).
int apply_thread_limit(int threads);

// Adds --memory-budget SIZE (every command that loads a scene): parsed as soon as it is given
// and set as the process's budget (common/memory_budget.h), so that the scene's OBJ meshes are
// checked against it while they load and the render's buffers after. `text` keeps what was
// given ("" = the default, half of the machine's memory).
CLI::Option* add_memory_budget_option(CLI::App& cmd, std::string& text);

// An option or positional naming a file refuses an empty path (one line, exit 2), instead of
// taking "" for "not given" (e.g. the built-in scene). Returns `option`.
CLI::Option* no_empty_path(CLI::Option* option);

// The machine's cores as TBB sees them (the process's affinity mask).
int core_count();

}  // namespace rayster::app
