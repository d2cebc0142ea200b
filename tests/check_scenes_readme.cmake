# Every scene file scenes/*.json and scenes/*.ray has an entry in scenes/README.md with its
# thumbnail, and every entry names a scene file that exists. An entry is a table row (a line
# starting with "|") whose first cell names the file and whose second shows its thumbnail, e.g.
# "| [`teapot.json`](teapot.json) | ![teapot](../lectures/figures/scenes/teapot.png) | ...".
# The scenes are globbed when the test runs, so a scene added without its row fails at once,
# without re-running CMake.
#
#   cmake -DSCENES=path/to/scenes -P check_scenes_readme.cmake
cmake_minimum_required(VERSION 3.25)  # if(IN_LIST) and the other policies of the project
if(NOT EXISTS ${SCENES}/README.md)
  message(FATAL_ERROR "${SCENES}/README.md is missing")
endif()
file(STRINGS ${SCENES}/README.md lines)
set(listed "")
set(no_thumbnail "")
foreach(line IN LISTS lines)
  if(NOT line MATCHES "^\\|([^|]*)\\|([^|]*)\\|")
    continue()
  endif()
  set(thumbnail "${CMAKE_MATCH_2}")
  if(CMAKE_MATCH_1 MATCHES "([A-Za-z0-9_.-]+\\.(json|ray))")
    set(file ${CMAKE_MATCH_1})
    list(APPEND listed ${file})
    # The thumbnail that lectures/figures/fig_scenes.py writes for the file, and it exists.
    string(REGEX REPLACE "\\.(json|ray)$" "" stem ${file})
    string(FIND "${thumbnail}" "(../lectures/figures/scenes/${stem}.png)" at)
    if(at EQUAL -1 OR NOT EXISTS ${SCENES}/../lectures/figures/scenes/${stem}.png)
      list(APPEND no_thumbnail ${file})
    endif()
  endif()
endforeach()

file(GLOB scenes RELATIVE ${SCENES} ${SCENES}/*.json ${SCENES}/*.ray)
list(SORT scenes)
set(missing "")
foreach(scene IN LISTS scenes)
  if(NOT scene IN_LIST listed)
    list(APPEND missing ${scene})
  endif()
endforeach()
set(stale "")
foreach(file IN LISTS listed)
  if(NOT EXISTS ${SCENES}/${file})
    list(APPEND stale ${file})
  endif()
endforeach()
if(missing OR stale OR no_thumbnail)
  message(FATAL_ERROR "scenes/README.md is out of date:\n"
                      "  scene files without a row: ${missing}\n"
                      "  rows naming no scene file: ${stale}\n"
                      "  rows without their thumbnail (lectures/figures/fig_scenes.py): "
                      "${no_thumbnail}")
endif()
list(LENGTH scenes n)
message(STATUS "scenes/README.md has an entry with a thumbnail for each of the ${n} scenes")
