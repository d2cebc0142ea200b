// cmd_gl.cpp: `rayster gl [SCENE] -o OUT.png [--aov OUT.exr] [--shading flat|gouraud|phong]
// [--size WxH] [--threads N] [--cull none|back] [--verbose] [--spot-on-directional]`.
//
// The third opinion: the same scene rendered by real OpenGL (OSMesa; llvmpipe here) from the
// common Frame (gl/renderer.h, docs/gl.md). The shared work (options, scene, outputs) is
// app/render_cli.h's, so bad input gets the same one message and exit 2, with nothing written.
#include <fmt/core.h>

#include <memory>

#include "app/commands.h"
#include "app/render_cli.h"
#include "common/error.h"
#include "common/frame.h"
#include "gl/renderer.h"

namespace rayster::app {

namespace {

struct GlArgs {
  RenderArgs render;
  bool verbose = false;
  bool spot_on_directional = false;
};

void run_gl(GlArgs& args) {
  if (!args.render.explain.empty())
    throw InputError("", "--explain",
                     "is not available for gl: OpenGL cannot show its steps "
                     "(use rayster raster --explain X,Y)");
  Scene scene = prepare(args.render);
  if (args.spot_on_directional && args.render.options.shading == ShadingMode::Phong)
    throw InputError("", "--spot-on-directional",
                     "needs GL's own lighting: use --shading gouraud or flat (phong is Rayster's "
                     "GLSL program, which follows the seed)");
  // llvmpipe reads LP_NUM_THREADS when the first context is made (gl/context.h).
  gl::set_llvmpipe_threads(args.render.options.threads);
  const Frame frame = make_frame(scene, args.render.options);
  gl::GlRenderer renderer(frame);
  renderer.set_spot_on_directional(args.spot_on_directional);
  if (args.verbose) {
    const gl::GlInfo& info = renderer.info();
    fmt::print("GL_RENDERER: {}\nGL_VERSION: {}\n", info.renderer, info.version);
    fmt::print("GL_MAX_LIGHTS {}, depth bits {}, subpixel bits {}\n", info.max_lights,
               info.depth_bits, info.subpixel_bits);
  }
  const Framebuffer fb = renderer.render();
  if (args.verbose)
    fmt::print("passes: {} pixels differ in depth between the colour and the ID pass\n",
               renderer.pass_depth_differences());
  write_outputs(args.render, fb);
}

}  // namespace

void add_gl_command(CLI::App& app) {
  auto args = std::make_shared<GlArgs>();
  CLI::App* cmd = app.add_subcommand(
      "gl",
      "Real OpenGL (OSMesa, Mesa's llvmpipe): the same scene through glLoadMatrix, glLight, "
      "glMaterial, GL_LIGHTING (gouraud, flat) or a GLSL program (phong); AOVs read back");
  add_render_options(*cmd, args->render);
  cmd->add_flag("-v,--verbose", args->verbose, "Print GL_RENDERER, GL_VERSION and GL's limits");
  cmd->add_flag("--spot-on-directional", args->spot_on_directional,
                "Pass directional lights' spot cutoff to GL as written (real OpenGL applies the "
                "cone to them; the seed, Rayster and the default here ignore it); gouraud or flat");
  cmd->callback([args] { run_gl(*args); });
}

}  // namespace rayster::app
