// rayster: one program, one subcommand per tool. Run `rayster --help`.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "app/commands.h"
#include "common/error.h"

int main(int argc, char** argv) {
  CLI::App app{
      "Rayster: which surface is visible at this pixel? Ray casting and z-buffer rasterization,\n"
      "side by side, on the same scene, camera, shaders and lighting (CSE 557, \"Hardware "
      "Rendering\").\nWithout a SCENE argument, every command uses the built-in default scene.",
      "rayster"};
  app.set_version_flag("--version", std::string("rayster ") + RAYSTER_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);

  using namespace rayster::app;
  add_serve_command(app);
  add_info_command(app);
  add_raycast_command(app);
  add_raster_command(app);
  CLI::App* bench = app.add_subcommand("bench", "Measure a renderer's speed (docs/performance.md)");
  bench->require_subcommand(1);
  add_bench_raycast_command(*bench);
  add_bench_raster_command(*bench);
  add_compare_command(app);
  add_bench_compare_command(*bench);
#ifdef RAYSTER_HAVE_GL
  add_gl_command(app);
  add_bench_gl_command(*bench);
#endif
  add_convert_command(app);
  add_ray_dialect_option(app);  // last: every command that reads a scene reads .ray files too

  if (argc == 1) {  // a bare `rayster`: show what it can do
    fmt::print("{}", app.help());
    return 0;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // A usage error is bad input too: one line, exit 2 (`rayster CMD --help` shows the usage).
    fmt::print(stderr, "rayster: {}\n", e.what());
    return rayster::kExitBadInput;
  } catch (const rayster::app::ExitStatus& s) {
    return s.code;  // the command finished and chose its exit code (compare: 1 = disagree)
  } catch (const rayster::InputError& e) {
    // Bad input: one message naming file, place and problem; nothing was written.
    fmt::print(stderr, "rayster: {}\n", e.what());
    return rayster::kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "rayster: internal error: {}\n", e.what());
    return 1;
  }
  return 0;
}
