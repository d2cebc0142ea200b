# The inner loops that docs/performance.md measures are vectorized in their AVX-512 versions.
# GCC drops vectorization without a word (a refactor that adds a branch, an alias it cannot rule
# out, a tuning flag lost), and the render is then still right, only slower; this test reads the
# compiled objects and fails when one of them has lost its vector code:
#
#   lighting_batch.cpp   calls libmvec's 16-lane exp2f and log2f (the lighting's powers with a
#                        fractional exponent; whole ones are products)
#   fragment_stage_batch.cpp  blends a whole vertex half (8 floats) at a time and transposes blocks
#                        of them with 8-lane shuffles (a block of fragments on many
#                        triangles), and blends 16 fragments at a time (a block on one)
#   rasterize.cpp        compares 16 floats at a time (the depth test along a row's span)
#   zbuffer.cpp          divides 8 doubles at a time (resolve_tile's blocks of pixels)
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
# In shade_tile's AVX-512 version, 8-lane (ymm) arithmetic is the per-fragment blend and its
# transposition: the blend across fragments uses 16 lanes (zmm).
set(shade_tile_v4 "--disassemble=_ZN7rayster10shade_tileERKNS_5FrameERKNS_9HitBufferERKNS_4TileERNS_11FramebufferE.arch_x86_64_v4")
expect(fragment_stage_batch.cpp ${OBJDUMP} "${shade_tile_v4}" "vmulps[ \t]+[-0-9a-fx]*\\([^\n]*%ymm"
       "the fragment stage's blend of each fragment's vertices (blend_each)")
expect(fragment_stage_batch.cpp ${OBJDUMP} "${shade_tile_v4}" "vunpcklps[^\n]*%ymm"
       "the fragment stage's transposition (transpose_8x8)")
expect(fragment_stage_batch.cpp ${OBJDUMP} "${shade_tile_v4}" "vmulps[^\n]*%zmm"
       "the fragment stage's blend of a block on one triangle (blend_one)")
expect(rasterize.cpp ${OBJDUMP} "-d" "vcmp[a-z]*ps[^\n]*%zmm" "the rasterizer's inner loop")
expect(zbuffer.cpp ${OBJDUMP} "-d" "vdivpd[^\n]*%zmm" "the resolve of a block of pixels")
