// gl_api.h: the one place that includes OpenGL: OSMesa's headers with the GL 1.x-4.5 entry
// points libOSMesa exports (GL_GLEXT_PROTOTYPES, for their types only), plus those it only
// hands out through OSMesaGetProcAddress (glClipControl, GL 4.5 / ARB_clip_control).
//
// The program does not link libOSMesa: loading it pulls in LLVM, which every command would
// pay for at start-up (docs/performance.md, "Start-up"). libOSMesa is opened with dlopen on
// the first GL call, and each entry point the renderer uses is looked up once into a table
// (functions()); the macros below turn every `glFoo(...)` in gl/ into a call through it, the
// way GL loaders (GLAD, libepoxy) do. A GL function gl/ starts to use is added to
// RAYSTER_GL_FUNCTIONS.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <string>

// Every OSMesa and GL entry point gl/ calls (glClipControl: clip_control()).
#define RAYSTER_GL_FUNCTIONS(X) \
  X(OSMesaCreateContextAttribs) \
  X(OSMesaDestroyContext)       \
  X(OSMesaGetProcAddress)       \
  X(OSMesaMakeCurrent)          \
  X(glAttachShader)             \
  X(glBindBuffer)               \
  X(glBindTexture)              \
  X(glBufferData)               \
  X(glClampColor)               \
  X(glClear)                    \
  X(glClearColor)               \
  X(glClearDepth)               \
  X(glColorPointer)             \
  X(glCompileShader)            \
  X(glCreateProgram)            \
  X(glCreateShader)             \
  X(glCullFace)                 \
  X(glDeleteBuffers)            \
  X(glDeleteProgram)            \
  X(glDeleteShader)             \
  X(glDeleteTextures)           \
  X(glDepthFunc)                \
  X(glDepthMask)                \
  X(glDisable)                  \
  X(glDisableClientState)       \
  X(glDrawArrays)               \
  X(glDrawElements)             \
  X(glEnable)                   \
  X(glEnableClientState)        \
  X(glFinish)                   \
  X(glFrontFace)                \
  X(glGenBuffers)               \
  X(glGenTextures)              \
  X(glGetError)                 \
  X(glGetIntegerv)              \
  X(glGetProgramInfoLog)        \
  X(glGetProgramiv)             \
  X(glGetShaderInfoLog)         \
  X(glGetShaderiv)              \
  X(glGetString)                \
  X(glGetUniformLocation)       \
  X(glLightModelfv)             \
  X(glLightModeli)              \
  X(glLightf)                   \
  X(glLightfv)                  \
  X(glLinkProgram)              \
  X(glLoadIdentity)             \
  X(glLoadMatrixf)              \
  X(glMaterialf)                \
  X(glMaterialfv)               \
  X(glMatrixMode)               \
  X(glNormalPointer)            \
  X(glPixelStorei)              \
  X(glReadPixels)               \
  X(glShadeModel)               \
  X(glShaderSource)             \
  X(glTexCoordPointer)          \
  X(glTexEnvi)                  \
  X(glTexImage2D)               \
  X(glTexParameteri)            \
  X(glUniform1i)                \
  X(glUseProgram)               \
  X(glVertexPointer)            \
  X(glViewport)

namespace rayster::gl {

// libOSMesa's entry points, with their declared types.
struct Functions {
#define RAYSTER_GL_MEMBER(name) decltype(&::name) name = nullptr;
  RAYSTER_GL_FUNCTIONS(RAYSTER_GL_MEMBER)
#undef RAYSTER_GL_MEMBER
};

// The table, filled on the first call: dlopen of libOSMesa, then every entry point. Throws
// std::runtime_error (one line: the library or the function missing, and the package) when
// libOSMesa cannot be loaded; later calls throw the same.
const Functions& functions();

// The current context's glClipControl (throws std::runtime_error when it has none).
void clip_control(GLenum origin, GLenum depth);

// Throws std::runtime_error naming `where` when glGetError reports an error.
void check_gl(const char* where);

// glGetString(name) as text ("" when null).
std::string gl_string(GLenum name);

}  // namespace rayster::gl

#ifndef RAYSTER_GL_LOADER
#define OSMesaCreateContextAttribs ::rayster::gl::functions().OSMesaCreateContextAttribs
#define OSMesaDestroyContext ::rayster::gl::functions().OSMesaDestroyContext
#define OSMesaGetProcAddress ::rayster::gl::functions().OSMesaGetProcAddress
#define OSMesaMakeCurrent ::rayster::gl::functions().OSMesaMakeCurrent
#define glAttachShader ::rayster::gl::functions().glAttachShader
#define glBindBuffer ::rayster::gl::functions().glBindBuffer
#define glBindTexture ::rayster::gl::functions().glBindTexture
#define glBufferData ::rayster::gl::functions().glBufferData
#define glClampColor ::rayster::gl::functions().glClampColor
#define glClear ::rayster::gl::functions().glClear
#define glClearColor ::rayster::gl::functions().glClearColor
#define glClearDepth ::rayster::gl::functions().glClearDepth
#define glColorPointer ::rayster::gl::functions().glColorPointer
#define glCompileShader ::rayster::gl::functions().glCompileShader
#define glCreateProgram ::rayster::gl::functions().glCreateProgram
#define glCreateShader ::rayster::gl::functions().glCreateShader
#define glCullFace ::rayster::gl::functions().glCullFace
#define glDeleteBuffers ::rayster::gl::functions().glDeleteBuffers
#define glDeleteProgram ::rayster::gl::functions().glDeleteProgram
#define glDeleteShader ::rayster::gl::functions().glDeleteShader
#define glDeleteTextures ::rayster::gl::functions().glDeleteTextures
#define glDepthFunc ::rayster::gl::functions().glDepthFunc
#define glDepthMask ::rayster::gl::functions().glDepthMask
#define glDisable ::rayster::gl::functions().glDisable
#define glDisableClientState ::rayster::gl::functions().glDisableClientState
#define glDrawArrays ::rayster::gl::functions().glDrawArrays
#define glDrawElements ::rayster::gl::functions().glDrawElements
#define glEnable ::rayster::gl::functions().glEnable
#define glEnableClientState ::rayster::gl::functions().glEnableClientState
#define glFinish ::rayster::gl::functions().glFinish
#define glFrontFace ::rayster::gl::functions().glFrontFace
#define glGenBuffers ::rayster::gl::functions().glGenBuffers
#define glGenTextures ::rayster::gl::functions().glGenTextures
#define glGetError ::rayster::gl::functions().glGetError
#define glGetIntegerv ::rayster::gl::functions().glGetIntegerv
#define glGetProgramInfoLog ::rayster::gl::functions().glGetProgramInfoLog
#define glGetProgramiv ::rayster::gl::functions().glGetProgramiv
#define glGetShaderInfoLog ::rayster::gl::functions().glGetShaderInfoLog
#define glGetShaderiv ::rayster::gl::functions().glGetShaderiv
#define glGetString ::rayster::gl::functions().glGetString
#define glGetUniformLocation ::rayster::gl::functions().glGetUniformLocation
#define glLightModelfv ::rayster::gl::functions().glLightModelfv
#define glLightModeli ::rayster::gl::functions().glLightModeli
#define glLightf ::rayster::gl::functions().glLightf
#define glLightfv ::rayster::gl::functions().glLightfv
#define glLinkProgram ::rayster::gl::functions().glLinkProgram
#define glLoadIdentity ::rayster::gl::functions().glLoadIdentity
#define glLoadMatrixf ::rayster::gl::functions().glLoadMatrixf
#define glMaterialf ::rayster::gl::functions().glMaterialf
#define glMaterialfv ::rayster::gl::functions().glMaterialfv
#define glMatrixMode ::rayster::gl::functions().glMatrixMode
#define glNormalPointer ::rayster::gl::functions().glNormalPointer
#define glPixelStorei ::rayster::gl::functions().glPixelStorei
#define glReadPixels ::rayster::gl::functions().glReadPixels
#define glShadeModel ::rayster::gl::functions().glShadeModel
#define glShaderSource ::rayster::gl::functions().glShaderSource
#define glTexCoordPointer ::rayster::gl::functions().glTexCoordPointer
#define glTexEnvi ::rayster::gl::functions().glTexEnvi
#define glTexImage2D ::rayster::gl::functions().glTexImage2D
#define glTexParameteri ::rayster::gl::functions().glTexParameteri
#define glUniform1i ::rayster::gl::functions().glUniform1i
#define glUseProgram ::rayster::gl::functions().glUseProgram
#define glVertexPointer ::rayster::gl::functions().glVertexPointer
#define glViewport ::rayster::gl::functions().glViewport
#endif
