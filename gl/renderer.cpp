#include "gl/renderer.h"

#include <fmt/core.h>

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "common/hit.h"
#include "gl/fixed_function.h"
#include "gl/mesh_buffers.h"
#include "gl/programs.h"
#include "gl/readback.h"
#include "gl/textures.h"

namespace rayster::gl {

struct GlRenderer::State {
  const Frame* frame;
  GlContext context;
  GlInfo info;
  std::vector<std::unique_ptr<MeshBuffers>> meshes;  // objectID order
  std::vector<std::uint32_t> first_ids;              // global ID of each object's triangle 0
  std::uint32_t end_id = 1;
  Textures textures;
  std::optional<Program> phong, normals;
  std::size_t depth_differences = 0;
  bool spot_on_directional = false;

  State(const Frame& f, ColorBuffer buffer) : frame(&f), context(f.width(), f.height(), buffer) {}

  bool flat() const { return frame->options.shading == ShadingMode::Flat; }
  bool phong_mode() const { return frame->options.shading == ShadingMode::Phong; }
  bool two_side() const { return frame->scene->light_model.two_side; }

  // What every pass shares: the camera, GL_LESS against 1, no blending, dithering or
  // culling unless --cull back (OpenGL's default is none).
  void common_state() const {
    load_camera(frame->camera);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glClearDepth(1.0);
    glDisable(GL_BLEND);
    glDisable(GL_DITHER);
    if (frame->options.cull == CullMode::Back) {
      glEnable(GL_CULL_FACE);
      glCullFace(GL_BACK);
    } else {
      glDisable(GL_CULL_FACE);
    }
  }

  void load_model_view(const ShadedObject& o) const {
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(&o.uniforms.model_view[0][0]);
  }

  void colour_pass() {
    common_state();
    const vec3 bg = frame->scene->image.background;
    glClearColor(bg.x, bg.y, bg.z, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    load_lights(frame->scene->light_model, frame->scene->lights, frame->camera.view(),
                info.max_lights, frame->scene->path, spot_on_directional);
    if (phong_mode()) {
      phong->use();
      phong->set("light_count", int(frame->scene->lights.size()));
      phong->set("local_viewer", frame->scene->light_model.local_viewer);
      phong->set("two_side", two_side());
      phong->set("tex", 0);
    } else {
      glUseProgram(0);
      glEnable(GL_LIGHTING);
      glEnable(GL_NORMALIZE);
      glShadeModel(flat() ? GL_FLAT : GL_SMOOTH);
    }
    for (std::size_t i = 0; i < meshes.size(); ++i) {
      const ShadedObject& o = frame->objects[i];
      load_model_view(o);
      load_material(*o.material);
      const bool textured = textures.bind(*o.material);
      if (phong_mode()) phong->set("textured", textured);
      if (flat())
        meshes[i]->draw_soup();
      else
        meshes[i]->draw_indexed();
    }
    glUseProgram(0);
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_2D);
    check_gl("the colour pass");
  }

  // Unique flat colours, nothing that could change them on the way to the buffer.
  void id_pass() {
    common_state();
    glUseProgram(0);
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_2D);
    glShadeModel(GL_FLAT);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (std::size_t i = 0; i < meshes.size(); ++i) {
      load_model_view(frame->objects[i]);
      meshes[i]->draw_soup();
    }
    check_gl("the ID pass");
  }

  void normal_pass() {
    common_state();
    glClampColor(GL_CLAMP_FRAGMENT_COLOR, GL_FALSE);  // negative components survive
    glClampColor(GL_CLAMP_READ_COLOR, GL_FALSE);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    normals->use();
    normals->set("two_side", two_side());
    for (std::size_t i = 0; i < meshes.size(); ++i) {
      load_model_view(frame->objects[i]);
      if (flat())
        meshes[i]->draw_soup();
      else
        meshes[i]->draw_indexed();
    }
    glUseProgram(0);
    check_gl("the normal pass");
  }
};

GlRenderer::GlRenderer(const Frame& frame, ColorBuffer buffer)
    : s_(std::make_unique<State>(frame, buffer)) {
  GlInfo& info = s_->info;
  info.renderer = s_->context.renderer();
  info.version = s_->context.version();
  info.max_lights = s_->context.max_lights();
  info.depth_bits = s_->context.depth_bits();
  info.subpixel_bits = s_->context.subpixel_bits();
  if (int(frame.scene->lights.size()) > info.max_lights)  // the message: fixed_function.cpp
    load_lights(frame.scene->light_model, frame.scene->lights, frame.camera.view(), info.max_lights,
                frame.scene->path);
  std::uint32_t next = 1;  // 0: background
  for (const ShadedObject& o : frame.objects) {
    s_->first_ids.push_back(next);
    s_->meshes.push_back(std::make_unique<MeshBuffers>(o, next));
    next += std::uint32_t(o.triangle_count());
  }
  s_->end_id = next;
  s_->phong.emplace(make_phong_program());
  s_->normals.emplace(make_normals_program());
  check_gl("uploading the scene");
}

GlRenderer::~GlRenderer() = default;

const GlInfo& GlRenderer::info() const {
  return s_->info;
}

void GlRenderer::draw() {
  s_->colour_pass();
  glFinish();
}

Framebuffer GlRenderer::render() {
  const Frame& frame = *s_->frame;
  Framebuffer fb(frame.width(), frame.height(), frame.scene->image.background);
  draw();
  const std::vector<vec4> colour = read_color();
  const std::vector<float> depth = read_depth();

  s_->id_pass();
  glFinish();
  const std::size_t bad = decode_ids(read_color(), s_->first_ids, s_->end_id, fb);
  if (bad)
    throw std::runtime_error(
        fmt::format("OpenGL: {} pixels of the ID pass decode to no triangle", bad));
  const std::vector<float> id_depth = read_depth();

  s_->normal_pass();
  glFinish();
  const std::vector<vec4> normal = read_color();

  s_->depth_differences = 0;
  for (std::size_t i = 0; i < fb.pixel_count(); ++i) {
    s_->depth_differences += depth[i] != id_depth[i];
    if (fb.object_id[i] == kBackground) continue;
    fb.color[i] = colour[i];
    fb.z[i] = float(frame.camera.eye_depth_from_window(depth[i]));
    fb.normal[i] = vec3(normal[i]);
  }
  return fb;
}

void GlRenderer::set_spot_on_directional(bool on) {
  s_->spot_on_directional = on;
}

std::size_t GlRenderer::pass_depth_differences() const {
  return s_->depth_differences;
}

Framebuffer render(const Frame& frame) {
  return GlRenderer(frame).render();
}

}  // namespace rayster::gl
