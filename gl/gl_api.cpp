#define RAYSTER_GL_LOADER 1  // the table's members by name, not the call macros
#include "gl/gl_api.h"

#include <dlfcn.h>
#include <fmt/core.h>

#include <stdexcept>

namespace rayster::gl {

namespace {

// Debian's libosmesa6 ships the versioned name; the unversioned one comes with -dev.
constexpr const char* kLibraries[] = {"libOSMesa.so.8", "libOSMesa.so"};

struct Loaded {
  Functions f;
  std::string error;  // empty when every entry point was found
};

Loaded load() {
  Loaded out;
  void* lib = nullptr;
  for (const char* name : kLibraries)
    if ((lib = dlopen(name, RTLD_NOW | RTLD_LOCAL)) != nullptr) break;
  if (!lib) {
    out.error = fmt::format(
        "OpenGL: cannot load {} (real OpenGL needs Mesa's OSMesa: apt-get install libosmesa6)",
        kLibraries[0]);
    return out;
  }
  // Kept open for the rest of the process: llvmpipe's threads and contexts live in it.
#define RAYSTER_GL_LOAD(name)                                             \
  out.f.name = reinterpret_cast<decltype(out.f.name)>(dlsym(lib, #name)); \
  if (!out.f.name && out.error.empty())                                   \
    out.error =                                                           \
        fmt::format("OpenGL: {} has no {} (a Mesa older than GL 4.5's?)", kLibraries[0], #name);
  RAYSTER_GL_FUNCTIONS(RAYSTER_GL_LOAD)
#undef RAYSTER_GL_LOAD
  return out;
}

}  // namespace

const Functions& functions() {
  static const Loaded loaded = load();
  if (!loaded.error.empty()) throw std::runtime_error(loaded.error);
  return loaded.f;
}

void clip_control(GLenum origin, GLenum depth) {
  using ClipControl = void(GLAPIENTRY*)(GLenum, GLenum);
  static const auto fn =
      reinterpret_cast<ClipControl>(functions().OSMesaGetProcAddress("glClipControl"));
  if (!fn) throw std::runtime_error("OpenGL: this OSMesa has no glClipControl (GL 4.5 needed)");
  fn(origin, depth);
}

void check_gl(const char* where) {
  const GLenum e = functions().glGetError();
  if (e != GL_NO_ERROR)
    throw std::runtime_error(fmt::format("OpenGL error 0x{:04x} in {}", e, where));
}

std::string gl_string(GLenum name) {
  const GLubyte* s = functions().glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

}  // namespace rayster::gl
