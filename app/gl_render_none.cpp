// gl_render_none.cpp: render_with_gl in a build without OSMesa (app/CMakeLists.txt).
#include "app/gl_render.h"
#include "common/error.h"

namespace rayster::app {

GlRender render_with_gl(const Frame& /*frame*/, const std::string& option) {
  throw InputError("", option,
                   "this rayster was built without OpenGL (OSMesa was not found when it was "
                   "configured: apt-get install libosmesa6-dev, then configure again)");
}

}  // namespace rayster::app
