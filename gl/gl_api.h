// gl_api.h: the one place that includes OpenGL: OSMesa's headers with the GL 1.x-4.5 entry
// points libOSMesa exports (GL_GLEXT_PROTOTYPES), plus those it only hands out through
// OSMesaGetProcAddress (glClipControl, GL 4.5 / ARB_clip_control).
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <string>

namespace rayster::gl {

// The current context's glClipControl (throws std::runtime_error when it has none).
void clip_control(GLenum origin, GLenum depth);

// Throws std::runtime_error naming `where` when glGetError reports an error.
void check_gl(const char* where);

// glGetString(name) as text ("" when null).
std::string gl_string(GLenum name);

}  // namespace rayster::gl
