# warped.cmake: `rayster raycast --warped` (parallel rays in NDC, raycast/warped.h) must agree
# with the perspective ray caster and with the rasterizer (issue 7, note 2, "the proof by
# running"; docs/raycast.md, "Warped space"). Included from tests/CMakeLists.txt.
#
#   warped SCENE MODE vs raycast|raster   check_warped.cmake: render both, `rayster compare
#                                         WARPED.exr OTHER.exr` must exit 0
#   warped refuses --explain              exit 2, one message naming both flags
#
# The scenes: the default scene (teapot, sphere, floor), near-plane crossing (the clip before
# the divide), a receding checkerboard (perspective-correct barycentrics: the texture would
# swim without the divide by w), interpenetrating objects (visibility decided mid-surface) and
# the teapot, in the shading modes that stress them.
set(RAYSTER_WARPED_CASES
    "default phong" "default flat" "near_crossing gouraud" "near_crossing phong"
    "checker_plane phong" "overlap phong" "interpenetrating gouraud" "teapot phong")
foreach(case ${RAYSTER_WARPED_CASES})
  string(REPLACE " " ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 mode)
  foreach(reference raycast raster)
    set(test "warped ${name} ${mode} agrees with ${reference}")
    add_test(NAME "${test}"
             COMMAND ${CMAKE_COMMAND} -DRAYSTER=$<TARGET_FILE:rayster>
                     -DSCENE=${PROJECT_SOURCE_DIR}/scenes/${name}.json -DREFERENCE=${reference}
                     -DSHADING=${mode} -DSIZE=${RAYSTER_EQUIVALENCE_SIZE}
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/warped/${name}-${mode}-${reference}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/check_warped.cmake)
    set_tests_properties("${test}" PROPERTIES LABELS "warped;equivalence")
  endforeach()
endforeach()

# --warped --explain explains the parallel ray in NDC (docs/raycast.md).
add_test(NAME "warped --explain follows the parallel ray"
         COMMAND ${CMAKE_COMMAND} -DRAYSTER=$<TARGET_FILE:rayster>
                 -DSCENE=${CMAKE_SOURCE_DIR}/scenes/warp_row.json
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_warped_explain.cmake)
set_tests_properties("warped --explain follows the parallel ray" PROPERTIES LABELS "warped")
