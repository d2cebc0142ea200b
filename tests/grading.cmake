# grading.cmake: `rayster compare SCENE --against IMAGE` grades Rayster's own mistakes as if
# they were students' (docs/grading.md), included from tests/CMakeLists.txt:
#
#   grading NAME    the image of catalogue mutation NAME (made by `rayster compare --mutate
#                   NAME`, the mutated renderer's side) as an EXR with AOVs, as a colour-only
#                   EXR and as an 8-bit PNG must fail (exit 1) with the diagnosis NAME; the
#                   other renderer's correct image must pass (exit 0) in all three forms; a
#                   flipped image must fail with no catalogue diagnosis; an image of another
#                   size is bad input (exit 2, both sizes named). check_grading.cmake.
#   grading script  scripts/grade.sh on three submissions: the CSV's rows.
#
# oiiotool (Debian's openimageio-tools) converts the images as a student's program would
# write them. The reports stay in the build tree: grading/NAME/*/against.json.
find_program(RAYSTER_OIIOTOOL oiiotool)
if(NOT RAYSTER_OIIOTOOL)
  message(STATUS "grading tests: off (oiiotool not found; apt-get install openimageio-tools)")
  return()
endif()
# name, the renderer it changes, its demonstration scene ("-": the built-in default scene)
set(RAYSTER_GRADING
    "affine|raster|scenes/checker_plane.json"
    "pixel-corner|raycast|-"
    "no-depth-test|raster|scenes/overlap.json"
    "no-near-clip|raycast|scenes/near_crossing.json")
foreach(entry ${RAYSTER_GRADING})
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 0 mutation)
  list(GET fields 1 side)
  list(GET fields 2 scene)
  if(NOT scene STREQUAL "-")
    set(scene ${PROJECT_SOURCE_DIR}/${scene})
  endif()
  add_test(NAME "grading ${mutation}"
           COMMAND ${CMAKE_COMMAND} -DRAYSTER=$<TARGET_FILE:rayster> -DOIIOTOOL=${RAYSTER_OIIOTOOL}
                   -DMUTATION=${mutation} -DSIDE=${side} -DSCENE=${scene}
                   -DSIZE=160x120
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/grading/${mutation}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_grading.cmake)
  set_tests_properties("grading ${mutation}" PROPERTIES LABELS "grading")
endforeach()

# scripts/grade.sh: a folder of submissions into grades.csv (check_grade_script.cmake).
add_test(NAME "grading script grades a folder into a CSV"
         COMMAND ${CMAKE_COMMAND} -DRAYSTER=$<TARGET_FILE:rayster>
                 -DGRADE_SH=${PROJECT_SOURCE_DIR}/scripts/grade.sh
                 -DSCENES=${PROJECT_SOURCE_DIR}/scenes
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/grading/script
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_grade_script.cmake)
set_tests_properties("grading script grades a folder into a CSV" PROPERTIES LABELS "grading")
