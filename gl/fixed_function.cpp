#include "gl/fixed_function.h"

#include <fmt/core.h>

#include "common/error.h"

namespace rayster::gl {

void load_camera(const Camera& camera) {
  glViewport(0, 0, camera.width(), camera.height());
  clip_control(GL_UPPER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
  glFrontFace(GL_CW);
  mat4 flip_y(1.0f);
  flip_y[1][1] = -1.0f;  // clip y -> -clip y
  const mat4 projection = flip_y * camera.projection();
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(&projection[0][0]);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

namespace {

void load_light(GLenum id, const Light& l, const mat4& view, bool spot_on_directional) {
  // GL transforms GL_POSITION and GL_SPOT_DIRECTION by the model-view matrix current at the
  // glLight call: the view matrix for a world-frame light, identity for one fixed to the eye.
  const mat4 at_call = l.frame == LightFrame::World ? view : mat4(1.0f);
  glLoadMatrixf(&at_call[0][0]);
  glEnable(id);
  glLightfv(id, GL_AMBIENT, &l.ambient[0]);
  glLightfv(id, GL_DIFFUSE, &l.diffuse[0]);
  glLightfv(id, GL_SPECULAR, &l.specular[0]);
  glLightfv(id, GL_POSITION, &l.position[0]);
  glLightfv(id, GL_SPOT_DIRECTION, &l.spot_direction[0]);
  glLightf(id, GL_SPOT_EXPONENT, l.spot_exponent);
  glLightf(id, GL_SPOT_CUTOFF, l.directional() && !spot_on_directional ? 180.0f : l.spot_cutoff);
  glLightf(id, GL_CONSTANT_ATTENUATION, l.constant_attenuation);
  glLightf(id, GL_LINEAR_ATTENUATION, l.linear_attenuation);
  glLightf(id, GL_QUADRATIC_ATTENUATION, l.quadratic_attenuation);
}

}  // namespace

void load_lights(const LightModel& model, std::span<const Light> lights, const mat4& view,
                 int max_lights, const std::string& scene_path, bool spot_on_directional) {
  if (int(lights.size()) > max_lights)
    throw InputError(
        scene_path, "/lights",
        fmt::format("the scene has {} lights; OpenGL's fixed-function pipeline here has "
                    "{} (GL_MAX_LIGHTS)",
                    lights.size(), max_lights));
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, &model.ambient[0]);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, model.local_viewer ? GL_TRUE : GL_FALSE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, model.two_side ? GL_TRUE : GL_FALSE);
  // GL_SINGLE_COLOR (the default): the specular term is added before GL_MODULATE, as in
  // docs/conventions.md's equation.
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  glMatrixMode(GL_MODELVIEW);
  for (int i = 0; i < max_lights; ++i) glDisable(GLenum(GL_LIGHT0 + i));
  for (std::size_t i = 0; i < lights.size(); ++i)
    load_light(GLenum(GL_LIGHT0 + i), lights[i], view, spot_on_directional);
  glLoadIdentity();
}

void load_material(const Material& m) {
  glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, &m.emission[0]);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, &m.ambient[0]);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, &m.diffuse[0]);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, &m.specular[0]);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess);
}

}  // namespace rayster::gl
