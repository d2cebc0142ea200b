# Fails when a C++ source file under the repository's source folders is not formatted as
# .clang-format says. Fix with: clang-format -i FILE (Debian's clang-format 14).
file(GLOB_RECURSE sources
     ${SOURCE_DIR}/app/*.cpp ${SOURCE_DIR}/app/*.h
     ${SOURCE_DIR}/common/*.cpp ${SOURCE_DIR}/common/*.h
     ${SOURCE_DIR}/compare/*.cpp ${SOURCE_DIR}/compare/*.h
     ${SOURCE_DIR}/gl/*.cpp ${SOURCE_DIR}/gl/*.h
     ${SOURCE_DIR}/raster/*.cpp ${SOURCE_DIR}/raster/*.h
     ${SOURCE_DIR}/raycast/*.cpp ${SOURCE_DIR}/raycast/*.h
     ${SOURCE_DIR}/tests/*.cpp ${SOURCE_DIR}/tests/*.h
     ${SOURCE_DIR}/fuzz/*.cpp ${SOURCE_DIR}/fuzz/*.h)
list(LENGTH sources n)
if(n EQUAL 0)
  message(FATAL_ERROR "no source files found under ${SOURCE_DIR}")
endif()
execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror ${sources}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "not clang-formatted (run clang-format -i on these files):\n${err}")
endif()
message(STATUS "${n} source files are formatted")
