# gl/: the OpenGL reference renderer (see gl/README.md). Optional: the top-level
# CMakeLists.txt adds this folder only when OSMesa is found (RAYSTER_HAVE_GL).
# libOSMesa is not linked: gl_api.cpp opens it with dlopen on the first GL call, so that the
# commands without OpenGL do not load it and LLVM at start-up (docs/performance.md,
# "Start-up"). Only OSMesa's headers are used at build time.
file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rayster_gl STATIC ${SOURCES})
target_include_directories(rayster_gl PRIVATE ${OSMesa_INCLUDE_DIRS})
target_link_libraries(rayster_gl PUBLIC rayster_common ${CMAKE_DL_LIBS} PRIVATE rayster_warnings)
target_compile_definitions(rayster_gl PUBLIC RAYSTER_HAVE_GL=1)
