// commands.h: the subcommands of `rayster`, one file each (app/cmd_*.cpp, app/bench_*.cpp).
#pragma once

#include <CLI/CLI.hpp>

namespace rayster::app {

// Thrown by a command that finished its work (every output written) and must leave with an
// exit code of its own, e.g. `rayster compare`'s 1 for "the renders disagree"; main() returns
// it. (Bad input is InputError, exit 2.)
struct ExitStatus {
  int code;
};

void add_info_command(CLI::App& app);
void add_raycast_command(CLI::App& app);
void add_raster_command(CLI::App& app);
// `rayster bench` is the parent; each renderer adds its own benchmark under it.
void add_bench_raycast_command(CLI::App& bench);
void add_bench_raster_command(CLI::App& bench);
void add_compare_command(CLI::App& app);
void add_bench_compare_command(CLI::App& bench);
// Only in a build with OpenGL (OSMesa; RAYSTER_HAVE_GL): `rayster gl` and `rayster bench gl`.
void add_gl_command(CLI::App& app);
void add_bench_gl_command(CLI::App& bench);
// `rayster serve`: the classroom viewer (app/cmd_serve.cpp, docs/viewer.md).
void add_serve_command(CLI::App& app);
// `rayster convert SCENE.ray -o SCENE.json` (cmd_convert.cpp).
void add_convert_command(CLI::App& app);
// --ray-dialect auto|g1|g2-uw|g2-ut on every (sub)command already added (cmd_convert.cpp).
void add_ray_dialect_option(CLI::App& app);

}  // namespace rayster::app
