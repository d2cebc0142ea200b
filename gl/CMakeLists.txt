# gl/: the OpenGL reference renderer (see gl/README.md). Optional: the top-level
# CMakeLists.txt adds this folder only when OSMesa is found (RAYSTER_HAVE_GL).
file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rayster_gl STATIC ${SOURCES})
target_link_libraries(rayster_gl PUBLIC rayster_common PRIVATE PkgConfig::OSMesa rayster_warnings)
target_compile_definitions(rayster_gl PUBLIC RAYSTER_HAVE_GL=1)
