# Every scene file scenes/*.json has an entry in scenes/README.md, and every entry names a scene
# file that exists. An entry is a table row (a line starting with "|") whose first cell names
# the file, e.g. "| [`teapot.json`](teapot.json) | ...". The scenes are globbed when the test
# runs, so a scene added without its row fails at once, without re-running CMake.
#
#   cmake -DSCENES=path/to/scenes -P check_scenes_readme.cmake
cmake_minimum_required(VERSION 3.25)  # if(IN_LIST) and the other policies of the project
if(NOT EXISTS ${SCENES}/README.md)
  message(FATAL_ERROR "${SCENES}/README.md is missing")
endif()
file(STRINGS ${SCENES}/README.md lines)
set(listed "")
foreach(line IN LISTS lines)
  if(line MATCHES "^\\|([^|]*)\\|" AND CMAKE_MATCH_1 MATCHES "([A-Za-z0-9_.-]+)\\.json")
    list(APPEND listed ${CMAKE_MATCH_1})
  endif()
endforeach()

file(GLOB scenes RELATIVE ${SCENES} ${SCENES}/*.json)
list(SORT scenes)
set(missing "")
foreach(scene IN LISTS scenes)
  get_filename_component(name ${scene} NAME_WE)
  if(NOT name IN_LIST listed)
    list(APPEND missing ${scene})
  endif()
endforeach()
set(stale "")
foreach(name IN LISTS listed)
  if(NOT EXISTS ${SCENES}/${name}.json)
    list(APPEND stale ${name}.json)
  endif()
endforeach()
if(missing OR stale)
  message(FATAL_ERROR "scenes/README.md is out of date:\n"
                      "  scene files without a row: ${missing}\n"
                      "  rows naming no scene file: ${stale}")
endif()
list(LENGTH scenes n)
message(STATUS "scenes/README.md has an entry for each of the ${n} scenes")
