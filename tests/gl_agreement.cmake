# gl_agreement.cmake: OpenGL agrees with our rasterizer, one ctest per scene in scenes/*.json
# in gouraud mode (tests/test_gl_agreement.cpp, docs/gl.md "Agreement"). Included from
# tests/CMakeLists.txt when the build has OSMesa (RAYSTER_HAVE_GL). Adding a scene file adds
# its test (the glob is re-checked at every build), as in equivalence.cmake.
file(GLOB RAYSTER_GL_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.json)
foreach(scene ${RAYSTER_GL_SCENES})
  get_filename_component(name ${scene} NAME_WE)
  set(test "gl agreement ${name} gouraud")
  add_test(NAME "${test}"
           COMMAND rayster_tests "gl agrees with the rasterizer on one scene (gouraud)")
  set_tests_properties("${test}" PROPERTIES
    LABELS "gl"
    ENVIRONMENT "RAYSTER_GL_SCENE=${scene};RAYSTER_GL_SIZE=${RAYSTER_EQUIVALENCE_SIZE}")
endforeach()
