# equivalence.cmake: the equivalence suite, included from tests/CMakeLists.txt
# (docs/compare.md, "The equivalence suite"):
#
#   equivalence SCENE MODE    every scene in scenes/*.json and *.ray x {flat, gouraud, phong}, rendered
#                             both ways at RAYSTER_EQUIVALENCE_SIZE, must agree: `rayster
#                             compare` exits 0 (no mismatch, ties only as classified and under
#                             their fractions, colour difference under its bounds; the numbers
#                             are compare/tolerances.h's). Adding a scene file adds its tests.
#   mutation NAME is caught   every mutation of the catalogue (compare/mutations.h) must make
#                             compare exit 1 and report the class the catalogue expects
#                             (check_mutation.cmake). This is the proof that the gate can fail.
#
# The maps and reports stay in the build tree: equivalence/SCENE-MODE/report.html and
# mutations/NAME/report.html.
set(RAYSTER_EQUIVALENCE_SIZE "320x240" CACHE STRING "Image size of the equivalence tests (WxH)")

file(GLOB RAYSTER_EQUIVALENCE_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.json
     ${PROJECT_SOURCE_DIR}/scenes/*.ray)
# Test scenes that are no showcase but must agree too: the OBJ cases of tests/data/obj (a concave
# face, a 1000-corner face, UTF-16, two usemtl materials and a texture), all in one scene.
list(APPEND RAYSTER_EQUIVALENCE_SCENES ${CMAKE_CURRENT_SOURCE_DIR}/data/scenes/obj_cases.json)
foreach(scene ${RAYSTER_EQUIVALENCE_SCENES})
  get_filename_component(name ${scene} NAME_WE)
  foreach(mode flat gouraud phong)
    add_test(NAME "equivalence ${name} ${mode}"
             COMMAND rayster compare ${scene} --shading ${mode} --size ${RAYSTER_EQUIVALENCE_SIZE}
                     --out ${CMAKE_CURRENT_BINARY_DIR}/equivalence/${name}-${mode})
    set_tests_properties("equivalence ${name} ${mode}" PROPERTIES LABELS "equivalence")
  endforeach()
endforeach()

# The .ray test scenes (tests/ray/, docs/ray-format.md), every construct of the format, in every
# shading mode as the scenes above.
file(GLOB RAYSTER_EQUIVALENCE_RAY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ray/*.ray)
foreach(scene ${RAYSTER_EQUIVALENCE_RAY_TESTS})
  get_filename_component(name ${scene} NAME_WE)
  foreach(mode flat gouraud phong)
    add_test(NAME "equivalence ray/${name} ${mode}"
             COMMAND rayster compare ${scene} --shading ${mode} --size ${RAYSTER_EQUIVALENCE_SIZE}
                     --out ${CMAKE_CURRENT_BINARY_DIR}/equivalence/ray-${name}-${mode})
    set_tests_properties("equivalence ray/${name} ${mode}" PROPERTIES LABELS "equivalence")
  endforeach()
endforeach()

# The mutation catalogue, by name (compare/mutations.h; `rayster compare --list-mutations`).
# Each runs on its own demonstration scene (what `--mutate NAME` picks without a SCENE).
# test_compare.cpp checks that this list and the catalogue name the same mutations.
set(RAYSTER_MUTATIONS affine pixel-corner no-depth-test no-near-clip)
foreach(mutation ${RAYSTER_MUTATIONS})
  add_test(NAME "mutation ${mutation} is caught"
           COMMAND ${CMAKE_COMMAND} -DRAYSTER=$<TARGET_FILE:rayster> -DMUTATION=${mutation}
                   -DSIZE=${RAYSTER_EQUIVALENCE_SIZE}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/mutations/${mutation}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_mutation.cmake)
  set_tests_properties("mutation ${mutation} is caught" PROPERTIES LABELS "equivalence;mutation")
endforeach()

# Reference against fast (check_paths.cmake): each renderer's --path reference against its
# --path fast, every scene in one shading mode (the scenes take turns), and every mode on the
# default scene. Small images: the reference loops are slow by design.
find_program(RAYSTER_OIIOTOOL oiiotool)
if(RAYSTER_OIIOTOOL)
  set(modes flat gouraud phong)
  set(turn 0)
  foreach(scene ${RAYSTER_EQUIVALENCE_SCENES})
    get_filename_component(name ${scene} NAME_WE)
    math(EXPR index "${turn} % 3")
    list(GET modes ${index} mode)
    math(EXPR turn "${turn} + 1")
    set(scene_modes ${mode})
    if(name STREQUAL "default")
      set(scene_modes flat gouraud phong)
    endif()
    foreach(renderer raycast raster)
      foreach(m ${scene_modes})
        set(test "paths ${renderer} ${name} ${m}: reference = fast")
        add_test(NAME "${test}"
                 COMMAND ${CMAKE_COMMAND} -DRAYSTER=$<TARGET_FILE:rayster>
                         -DOIIOTOOL=${RAYSTER_OIIOTOOL} -DRENDERER=${renderer} -DSCENE=${scene}
                         -DMODE=${m} -DSIZE=160x120
                         -DOUT=${CMAKE_CURRENT_BINARY_DIR}/paths/${renderer}-${name}-${m}
                         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_paths.cmake)
        set_tests_properties("${test}" PROPERTIES LABELS "equivalence;paths")
      endforeach()
    endforeach()
  endforeach()
endif()
