# The inner loops that docs/performance.md measures are vectorized in their AVX-512 versions.
# GCC drops vectorization without a word (a refactor that adds a branch, an alias it cannot rule
# out, a tuning flag lost), and the render is then still right, only slower; this test reads the
# compiled objects and fails when one of them has lost its vector code:
#
#   lighting_batch.cpp   calls libmvec's 16-lane exp2f and log2f (the powers of the lighting)
#   fragment_stage.cpp   gathers 16 floats at a time (each fragment's vertices' varyings)
#   rasterize.cpp        compares 8 doubles at a time (the edge functions of a block of pixels)
#
#   cmake -DOBJECTS=a.o|b.o|... -DOBJDUMP=objdump -DNM=nm -P check_vectorized.cmake
cmake_minimum_required(VERSION 3.25)
string(REPLACE "|" ";" objects "${OBJECTS}")

# The object built from `source`, or a failure naming it.
function(object_of source out)
  foreach(o IN LISTS objects)
    if(o MATCHES "/${source}\\.o$")
      set(${out} ${o} PARENT_SCOPE)
      return()
    endif()
  endforeach()
  message(FATAL_ERROR "no object file for ${source} among: ${objects}")
endfunction()

# Fails unless `tool args object` prints a line matching `pattern`.
function(expect source tool args pattern what)
  object_of(${source} object)
  execute_process(COMMAND ${tool} ${args} ${object} OUTPUT_VARIABLE text RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${tool} ${args} ${object} failed (${rc})")
  endif()
  string(REGEX MATCHALL "[^\n]*${pattern}[^\n]*" found "${text}")
  list(LENGTH found n)
  if(n EQUAL 0)
    message(FATAL_ERROR "${source}: ${what} is no longer vectorized: no instruction or symbol "
                        "matching '${pattern}' in ${object}")
  endif()
  message(STATUS "${source}: ${what}: ${n} matching lines")
endfunction()

expect(lighting_batch.cpp ${NM} "" "_ZGVeN16v_exp2f" "the lighting's powers (exp2f)")
expect(lighting_batch.cpp ${NM} "" "_ZGVeN16v_log2f" "the lighting's powers (log2f)")
expect(fragment_stage.cpp ${OBJDUMP} "-d" "vgatherdps[^\n]*%zmm" "the fragment stage's blend")
expect(rasterize.cpp ${OBJDUMP} "-d" "vcmp[a-z]*pd[^\n]*%zmm" "the rasterizer's inner loop")
