# The one command-line program: `rayster` with subcommands (app/main.cpp lists them).
file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The subcommands that drive real OpenGL (cmd_gl.cpp, bench_gl.cpp, gl_render.cpp) build only
# with OSMesa; main.cpp adds them when RAYSTER_HAVE_GL is defined. Without it,
# gl_render_none.cpp answers `compare --with-gl` with a clear message.
if(RAYSTER_HAVE_GL)
  list(FILTER SOURCES EXCLUDE REGEX "/gl_render_none\\.cpp$")
else()
  list(FILTER SOURCES EXCLUDE REGEX "/(cmd_gl|bench_gl|gl_render)\\.cpp$")
endif()
# `rayster serve`'s page (app/web/) compiled in: web_assets.cpp is made from its files.
file(GLOB WEB_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DWEB_DIR=${CMAKE_CURRENT_SOURCE_DIR}/web
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/web_assets.cmake
  DEPENDS ${WEB_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/web_assets.cmake
  COMMENT "Compiling the viewer's page (app/web/) into the program")
add_executable(rayster ${SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
target_link_libraries(rayster PRIVATE rayster_common rayster_raycast rayster_raster rayster_compare
                      CLI11::CLI11 PkgConfig::HTTPLIB rayster_warnings)
if(RAYSTER_HAVE_GL)
  target_link_libraries(rayster PRIVATE rayster_gl)  # defines RAYSTER_HAVE_GL
endif()
set_target_properties(rayster PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS rayster RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
