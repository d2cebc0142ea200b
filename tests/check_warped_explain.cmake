# `rayster raycast --warped --explain X,Y` explains the parallel ray in NDC: exit code 0, the
# slide's steps for the warped ray, every object listed, the render's own hit, and with --json
# one document saying it is warped and giving each crossing's t_ndc.
execute_process(COMMAND ${RAYSTER} raycast ${SCENE} --warped --explain 200,130 -q
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "expected exit code 0, got ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
foreach(phrase "Send a parallel ray" "direction      (0, 0, 1)" "Object by object:"
               "near_box (objectID 1)" "missed" "middle_box (objectID 2), triangle 8"
               "NDC, origin + t_ndc * direction" "The render's hit for this pixel is the same")
  string(FIND "${out}" "${phrase}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the explanation lacks \"${phrase}\":\n${out}")
  endif()
endforeach()
execute_process(COMMAND ${RAYSTER} raycast ${SCENE} --warped --explain 200,130 --json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "--json: expected exit code 0, got ${rc}\nstderr: ${err}")
endif()
string(JSON warped GET "${out}" warped)
string(JSON matches GET "${out}" matches_render)
string(JSON t_ndc GET "${out}" crossings 0 t_ndc)
string(JSON objects LENGTH "${out}" objects)
if(NOT warped OR NOT matches OR NOT objects EQUAL 4 OR t_ndc LESS_EQUAL 0)
  message(FATAL_ERROR "unexpected --json: warped ${warped}, matches_render ${matches}, "
                      "${objects} objects, t_ndc ${t_ndc}")
endif()
