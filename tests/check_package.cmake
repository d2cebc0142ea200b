# The Debian package (label package; README.md, "Installing"): BUILD is the build folder, OUT a
# scratch folder. Builds rayster_*.deb with `cpack -G DEB`, checks its file list and Depends,
# unpacks it with dpkg-deb -x into OUT/root and runs the unpacked program from there, away from
# the source tree: --version, info, a compare of the installed default scene, and a mutation
# whose scene the program must find in the installed share/rayster/scenes (common/data_dir.h).
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY ${OUT})
  set(rc "${rc}" PARENT_SCOPE)
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()
function(must_succeed)
  run(${ARGN})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN}: exit ${rc}\nstdout: ${out}\nstderr: ${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

must_succeed(${CPACK} -G DEB --config ${BUILD}/CPackConfig.cmake -B ${OUT}/deb)
file(GLOB debs ${OUT}/deb/rayster_*.deb)
list(LENGTH debs n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "expected one rayster_*.deb in ${OUT}/deb, found: ${debs}")
endif()
message(STATUS "package: ${debs}")

# The file list: the program, the scenes with their texture, the docs and the lecture notes.
must_succeed(${DPKG_DEB} -c ${debs})
foreach(path ./usr/bin/rayster ./usr/share/rayster/scenes/default.json
             ./usr/share/rayster/scenes/overlap.json ./usr/share/rayster/scenes/textures/checker.png
             ./usr/share/rayster/scripts/grade.sh
             ./usr/share/doc/rayster/README.md ./usr/share/doc/rayster/docs/grading.md
             ./usr/share/doc/rayster/lectures/01-ray-casting.md
             ./usr/share/doc/rayster/lectures/figures/01/render.png)
  string(REPLACE "." "\\." pattern "${path}")
  if(NOT out MATCHES " ${pattern}\n")
    message(FATAL_ERROR "the package lacks ${path}:\n${out}")
  endif()
endforeach()
if(out MATCHES "rayster_tests|\\.cpp\n|CMakeLists")
  message(FATAL_ERROR "the package holds build or source files:\n${out}")
endif()

# Depends: computed by dpkg-shlibdeps from what the program links.
must_succeed(${DPKG_DEB} -f ${debs} Depends)
foreach(lib libembree3 libopenimageio libtbb libfmt libc6)
  if(NOT out MATCHES "${lib}")
    message(FATAL_ERROR "Depends does not name ${lib}: ${out}")
  endif()
endforeach()
message(STATUS "Depends: ${out}")

# Unpacked into a temporary root, run from there (the working folder is OUT, not the source).
must_succeed(${DPKG_DEB} -x ${debs} ${OUT}/root)
set(rayster ${OUT}/root/usr/bin/rayster)
must_succeed(${rayster} --version)
if(NOT out MATCHES "^rayster ${VERSION}")
  message(FATAL_ERROR "rayster --version: ${out}, expected rayster ${VERSION}")
endif()
must_succeed(${rayster} info)
set(scene ${OUT}/root/usr/share/rayster/scenes/default.json)
must_succeed(${rayster} compare ${scene} --size 160x120 --out ${OUT}/compare -q)
file(READ ${OUT}/compare/report.json report)
string(JSON verdict GET "${report}" verdict)
message(STATUS "installed default scene: compare verdict ${verdict}")
# Without a SCENE a mutation runs on its catalogue scene: the installed one.
run(${rayster} compare --mutate no-depth-test --size 160x120 --out ${OUT}/mutation -q)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "installed compare --mutate no-depth-test: exit ${rc} (expected 1)\n${err}")
endif()
file(READ ${OUT}/mutation/report.json report)
string(JSON used GET "${report}" scene)
if(NOT used STREQUAL "${OUT}/root/usr/share/rayster/scenes/overlap.json")
  message(FATAL_ERROR "the installed program used ${used}, not its installed scenes/overlap.json")
endif()
