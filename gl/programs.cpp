#include "gl/programs.h"

#include <fmt/core.h>

#include <stdexcept>
#include <string>

namespace rayster::gl {

namespace {

// n_e and v_e per vertex, as common/phong.cpp's vertex shader attaches them ("varying").
// GL_NORMALIZE's counterpart: n_e is unit at the vertices (common's transform_vertex).
const char* const kVertex = R"(#version 120
varying vec3 v_e;
varying vec3 n_e;
void main() {
  v_e = vec3(gl_ModelViewMatrix * gl_Vertex);
  n_e = normalize(gl_NormalMatrix * gl_Normal);
  gl_TexCoord[0] = gl_MultiTexCoord0;
  gl_Position = ftransform();
}
)";

// docs/conventions.md, "Shading: the OpenGL lighting model, exactly", term by term as
// common/lighting.cpp's light_fragment: directional lights ignore attenuation and spot; x^0 is
// 1 (GLSL leaves pow(0, 0) undefined); the half vector of VP = -V is 0; f_i = (n.VP > 0).
const char* const kPhongFragment = R"(#version 120
uniform int light_count;
uniform bool local_viewer;
uniform bool two_side;
uniform bool textured;
uniform sampler2D tex;
varying vec3 v_e;
varying vec3 n_e;

float pow_0_0_is_1(float x, float e) { return e == 0.0 ? 1.0 : pow(x, e); }

vec3 normalize_or_zero(vec3 n) { float l = length(n); return l > 0.0 ? n / l : vec3(0.0); }

void main() {
  vec3 N = normalize_or_zero(n_e);
  if (two_side && !gl_FrontFacing) N = -N;
  vec3 V = local_viewer ? normalize(-v_e) : vec3(0.0, 0.0, 1.0);
  vec3 k_a = gl_FrontMaterial.ambient.rgb, k_d = gl_FrontMaterial.diffuse.rgb;
  vec3 k_s = gl_FrontMaterial.specular.rgb;
  float n_s = gl_FrontMaterial.shininess;
  vec3 sum = gl_FrontMaterial.emission.rgb + k_a * gl_LightModel.ambient.rgb;
  for (int i = 0; i < 8; ++i) {
    if (i >= light_count) break;
    vec4 pos = gl_LightSource[i].position;
    vec3 VP;
    float att = 1.0, spot = 1.0;
    if (pos.w == 0.0) {
      VP = normalize(pos.xyz);
    } else {
      vec3 to_light = pos.xyz / pos.w - v_e;
      float r = length(to_light);
      VP = to_light / r;
      att = 1.0 / (gl_LightSource[i].constantAttenuation + gl_LightSource[i].linearAttenuation * r +
                   gl_LightSource[i].quadraticAttenuation * r * r);
      if (gl_LightSource[i].spotCutoff != 180.0) {
        float c = dot(-VP, normalize(gl_LightSource[i].spotDirection));
        spot = c >= gl_LightSource[i].spotCosCutoff
                   ? pow_0_0_is_1(max(c, 0.0), gl_LightSource[i].spotExponent) : 0.0;
      }
    }
    vec3 h = normalize_or_zero(VP + V);
    float n_dot_vp = dot(N, VP);
    float f = n_dot_vp > 0.0 ? 1.0 : 0.0;
    float scale = att * spot;
    sum += scale * (k_a * gl_LightSource[i].ambient.rgb
                    + max(n_dot_vp, 0.0) * k_d * gl_LightSource[i].diffuse.rgb
                    + f * pow_0_0_is_1(max(dot(N, h), 0.0), n_s) * k_s * gl_LightSource[i].specular.rgb);
  }
  vec4 color = clamp(vec4(sum, gl_FrontMaterial.diffuse.a), 0.0, 1.0);
  if (textured) color *= texture2D(tex, gl_TexCoord[0].st);
  gl_FragColor = color;
}
)";

// Written unclamped into the float colour buffer (glClampColor off): N itself, not N/2 + 1/2.
const char* const kNormalsFragment = R"(#version 120
uniform bool two_side;
varying vec3 v_e;
varying vec3 n_e;
void main() {
  float l = length(n_e);
  vec3 N = l > 0.0 ? n_e / l : vec3(0.0);
  if (two_side && !gl_FrontFacing) N = -N;
  gl_FragColor = vec4(N, 1.0);
}
)";

GLuint compile(const char* program, GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = GL_FALSE;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw std::runtime_error(fmt::format("OpenGL: the {} program's {} shader does not compile: {}",
                                         program, type == GL_VERTEX_SHADER ? "vertex" : "fragment",
                                         log));
  }
  return s;
}

}  // namespace

Program::Program(const char* name, const char* vertex_source, const char* fragment_source) {
  const GLuint vs = compile(name, GL_VERTEX_SHADER, vertex_source);
  const GLuint fs = compile(name, GL_FRAGMENT_SHADER, fragment_source);
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetProgramInfoLog(id_, sizeof log, nullptr, log);
    glDeleteProgram(id_);
    throw std::runtime_error(fmt::format("OpenGL: the {} program does not link: {}", name, log));
  }
}

Program::~Program() {
  if (id_) glDeleteProgram(id_);
}

void Program::set(const char* uniform, int value) const {
  glUniform1i(glGetUniformLocation(id_, uniform), value);
}

Program make_phong_program() {
  return Program("phong", kVertex, kPhongFragment);
}
Program make_normals_program() {
  return Program("normals", kVertex, kNormalsFragment);
}

}  // namespace rayster::gl
