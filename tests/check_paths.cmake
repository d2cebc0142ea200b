# check_paths.cmake: one renderer's reference path (--path reference: raster/reference.cpp,
# raycast/reference.cpp, shaded one pixel at a time) against its fast path on one scene.
# The hits must be the same: for the rasterizer objectID, primID and Z bit for bit (its two
# loops do the same arithmetic); for the ray caster objectID (a ray through an edge shared by
# two triangles may keep either one in single rays and in packets, a tie that
# tests/test_raycast_reference.cpp bounds, with the depths). The colour agrees to within the
# batch shader's tolerance (1e-5: tests/test_render_buffers.cpp).
#
#   cmake -DRAYSTER=... -DOIIOTOOL=... -DRENDERER=raycast|raster -DSCENE=... -DMODE=...
#         -DSIZE=WxH -DOUT=DIR -P check_paths.cmake
file(MAKE_DIRECTORY ${OUT})
set(extra)
if(RENDERER STREQUAL "raycast")
  set(extra --robust)
endif()
foreach(path reference fast)
  execute_process(COMMAND ${RAYSTER} ${RENDERER} ${SCENE} --shading ${MODE} --size ${SIZE}
                          --path ${path} ${extra} -o ${OUT}/${path}.png --aov ${OUT}/${path}.exr -q
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "rayster ${RENDERER} --path ${path} failed (exit ${rc})")
  endif()
endforeach()

set(hits objectID)
if(RENDERER STREQUAL "raster")
  set(hits objectID,primID,Z)
endif()
execute_process(COMMAND ${OIIOTOOL} ${OUT}/reference.exr --ch ${hits} ${OUT}/fast.exr --ch ${hits}
                        --fail 0 --failpercent 0 --diff
                RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the paths' hits (${hits}) differ:\n${log}")
endif()
execute_process(COMMAND ${OIIOTOOL} ${OUT}/reference.exr --ch R,G,B,A ${OUT}/fast.exr --ch R,G,B,A
                        --fail 1e-5 --failpercent 0 --diff
                RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the paths' colours differ by more than 1e-5:\n${log}")
endif()
