# check_gl_lazy.cmake: only the commands that use real OpenGL load libOSMesa (and with it
# LLVM): gl/gl_api.h opens it on the first GL call. The dynamic loader's own trace
# (LD_DEBUG=libs) lists every library a run loads.
#   cmake -DRAYSTER=path/to/rayster -DOUT=scratch -P check_gl_lazy.cmake
file(MAKE_DIRECTORY ${OUT})
function(loaded_libraries out)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_DEBUG=libs ${RAYSTER} ${ARGN}
                  WORKING_DIRECTORY ${OUT} RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "rayster ${ARGN} failed (${rc}): ${e}")
  endif()
  set(${out} "${o}${e}" PARENT_SCOPE)
endfunction()
foreach(args "--version" "info" "raycast;--size;64x48;-o;r.png")
  loaded_libraries(trace ${args})
  if(trace MATCHES "libOSMesa|libLLVM")
    message(FATAL_ERROR "rayster ${args} loaded libOSMesa or LLVM")
  endif()
endforeach()
loaded_libraries(trace gl --size 64x48 -o g.png)
if(NOT trace MATCHES "libOSMesa")
  message(FATAL_ERROR "rayster gl did not load libOSMesa (is the trace empty?)")
endif()
