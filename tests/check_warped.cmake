# Runs `rayster raycast --warped` (parallel rays in NDC) and the reference renderer REFERENCE
# (raycast: the perspective pinhole caster; raster: the z-buffer rasterizer) on SCENE, writes
# both AOV files, and requires `rayster compare WARPED.exr REFERENCE.exr` to exit 0: the same
# objectIDs and primIDs pixel for pixel (only the ties compare/tolerances.h allows), eye depths
# equal within the depth tolerance, colours within 1/255. Both ray casters run in robust mode
# (docs/raycast.md, "Holes"). Also checks that the warp's summary line was printed and that
# the comparison covered surface pixels (agreement on an empty image would prove nothing).
#
#   cmake -DRAYSTER=... -DSCENE=... -DREFERENCE=raycast|raster -DSHADING=... -DSIZE=WxH
#         -DOUT=DIR -P check_warped.cmake
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
set(common_args ${SCENE} --shading ${SHADING} --size ${SIZE})

execute_process(COMMAND ${RAYSTER} raycast ${common_args} --warped --robust
                        -o ${OUT}/warped.png --aov ${OUT}/warped.exr
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rayster raycast --warped exited ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
string(FIND "${out}" "warped into NDC:" at)
if(at EQUAL -1)
  message(FATAL_ERROR "rayster raycast --warped did not print its summary: ${out}")
endif()
message(STATUS "${out}")

if(REFERENCE STREQUAL "raycast")
  set(reference_args raycast ${common_args} --robust)
elseif(REFERENCE STREQUAL "raster")
  set(reference_args raster ${common_args})
else()
  message(FATAL_ERROR "REFERENCE must be raycast or raster, got '${REFERENCE}'")
endif()
execute_process(COMMAND ${RAYSTER} ${reference_args} -o ${OUT}/${REFERENCE}.png
                        --aov ${OUT}/${REFERENCE}.exr
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rayster ${REFERENCE} exited ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()

execute_process(COMMAND ${RAYSTER} compare ${OUT}/warped.exr ${OUT}/${REFERENCE}.exr
                        --scene ${SCENE} --shading ${SHADING} --out ${OUT}/compare
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "warped vs ${REFERENCE}: compare exited ${rc} (0 = agree)\n${out}\n${err}\n"
                      "report: ${OUT}/compare/report.html")
endif()
file(READ ${OUT}/compare/report.json report)
string(JSON agree GET "${report}" classes agree)
string(JSON mismatch GET "${report}" classes mismatch)
if(NOT mismatch EQUAL 0)
  message(FATAL_ERROR "compare exited 0 but reports ${mismatch} mismatches")
endif()
# Surface pixels: an image of background only would "agree" trivially. Every scene the
# suite uses covers at least a tenth of the image.
string(JSON covered GET "${report}" covered_pixels)
string(JSON pixels GET "${report}" pixels)
math(EXPR min_covered "${pixels} / 10")
if(covered LESS min_covered)
  message(FATAL_ERROR "only ${covered} of ${pixels} pixels show a surface: nothing to agree on")
endif()
# The ties were checked against the scene's triangles, not just counted.
string(JSON checked GET "${report}" geometry_checked)
if(NOT checked)
  message(FATAL_ERROR "compare did not check the ties against the scene's geometry")
endif()
string(JSON color_max GET "${report}" color max)
message(STATUS "warped vs ${REFERENCE}: ${agree} of ${pixels} pixels agree (${covered} show a "
               "surface), 0 mismatches, max colour difference ${color_max}")
