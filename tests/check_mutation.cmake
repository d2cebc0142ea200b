# Runs `rayster compare --mutate MUTATION` on the mutation's own scene and checks that the
# gate fails as the catalogue says it must: exit code 1 (disagree, not 0 and not 2 for bad
# input) and report.json's "mutation": {"detected": true}, i.e. compare saw the expected class.
execute_process(COMMAND ${RAYSTER} compare --mutate ${MUTATION} --size ${SIZE} --out ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "expected exit code 1 (disagree), got ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
file(READ ${OUT}/report.json report)
string(JSON detected GET "${report}" mutation detected)
string(JSON expected GET "${report}" mutation expected)
string(JSON observed GET "${report}" mutation observed)
if(NOT detected)
  message(FATAL_ERROR "mutation ${MUTATION}: expected \"${expected}\", not seen: ${observed}\n${out}")
endif()
message(STATUS "mutation ${MUTATION} caught as ${expected}: ${observed}")
