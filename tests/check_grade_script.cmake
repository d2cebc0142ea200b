# scripts/grade.sh grades a folder of submissions into a CSV (docs/grading.md): GRADE_SH,
# RAYSTER, SCENES, OUT. Three students on one scene: a correct image (the ray caster's, graded
# as the rasterizer's), the rasterizer without its depth test, and none.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT}/subs/ann ${OUT}/subs/ben ${OUT}/subs/cy)
file(WRITE ${OUT}/assignment.txt
     "# name scene flags\noverlap ${SCENES}/overlap.json --size 160x120 --shading phong\n")
execute_process(COMMAND ${RAYSTER} compare ${SCENES}/overlap.json --mutate no-depth-test
                        --size 160x120 --out ${OUT}/made -q)
file(COPY_FILE ${OUT}/made/raycast.exr ${OUT}/subs/ann/overlap.exr)
file(COPY_FILE ${OUT}/made/raster.exr ${OUT}/subs/ben/overlap.exr)
execute_process(COMMAND ${GRADE_SH} ${OUT}/assignment.txt ${OUT}/subs -o ${OUT}/grades -j 2
                        --as raster --rayster ${RAYSTER}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "grade.sh: expected exit 1 (not every row passes), got ${rc}\n${out}${err}")
endif()
file(STRINGS ${OUT}/grades/grades.csv rows)
set(expected "student,scene,verdict,diagnosis,mismatches,max_levels,report"
             "^ann,overlap,pass,,0,"
             "^ben,overlap,fail,no-depth-test,[1-9][0-9]*,"
             "^cy,overlap,missing,")
list(LENGTH rows n)
if(NOT n EQUAL 4)
  message(FATAL_ERROR "grades.csv: expected 4 lines, got ${n}:\n${rows}")
endif()
foreach(i RANGE 3)
  list(GET rows ${i} row)
  list(GET expected ${i} pattern)
  if(NOT row MATCHES "${pattern}")
    message(FATAL_ERROR "grades.csv line ${i}: \"${row}\" does not match \"${pattern}\"")
  endif()
endforeach()
message(STATUS "${out}")
