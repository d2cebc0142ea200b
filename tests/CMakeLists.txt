# tests/: Catch2 unit tests (one executable, every TEST_CASE discovered by ctest) and
# command-line tests of the `rayster` program (bad input, exit codes).
include(Catch)
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# test_serve*.cpp talk HTTP to `rayster serve`: their own executable, the only one that needs
# cpp-httplib's compile flags.
list(FILTER TEST_SOURCES EXCLUDE REGEX "/test_serve[^/]*\\.cpp$")
# test_gl_*.cpp drive real OpenGL: built only with OSMesa (RAYSTER_HAVE_GL, docs/gl.md).
if(NOT RAYSTER_HAVE_GL)
  list(FILTER TEST_SOURCES EXCLUDE REGEX "/test_gl_[^/]*\\.cpp$")
endif()
add_executable(rayster_tests ${TEST_SOURCES})
target_link_libraries(rayster_tests PRIVATE rayster_common rayster_raycast rayster_raster
                      rayster_compare Catch2::Catch2 rayster_warnings)
if(RAYSTER_HAVE_GL)
  target_link_libraries(rayster_tests PRIVATE rayster_gl)
endif()
target_compile_definitions(rayster_tests PRIVATE
  RAYSTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RAYSTER_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  RAYSTER_BINARY="$<TARGET_FILE:rayster>")
add_dependencies(rayster_tests rayster)
catch_discover_tests(rayster_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

file(GLOB SERVE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_serve*.cpp)
add_executable(rayster_serve_tests main.cpp ${SERVE_TEST_SOURCES})
target_link_libraries(rayster_serve_tests PRIVATE Catch2::Catch2 nlohmann_json::nlohmann_json
                      fmt::fmt PkgConfig::HTTPLIB rayster_warnings)
target_include_directories(rayster_serve_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(rayster_serve_tests PRIVATE
  RAYSTER_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  RAYSTER_BINARY="$<TARGET_FILE:rayster>")
add_dependencies(rayster_serve_tests rayster)
catch_discover_tests(rayster_serve_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# Every bad scene in tests/bad_scenes/ is refused by `rayster info` with exit code 2 and a
# message naming the file; the expected words are in the scene's first line: // expect: ...
file(GLOB BAD_SCENES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad_scenes/*.json
     ${CMAKE_CURRENT_SOURCE_DIR}/bad_scenes/*.ray)
foreach(scene ${BAD_SCENES})
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME "bad scene ${name} is refused with exit 2"
           COMMAND ${CMAKE_COMMAND} -DRAYSTER=$<TARGET_FILE:rayster> -DSCENE=${scene}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_scene.cmake)
endforeach()

# The equivalence suite and the mutation catalogue (docs/compare.md).
include(${CMAKE_CURRENT_SOURCE_DIR}/equivalence.cmake)
# Rayster's mutations graded as students' images (docs/grading.md).
include(${CMAKE_CURRENT_SOURCE_DIR}/grading.cmake)
# OpenGL agrees with the rasterizer on every scene (only with OSMesa).
if(RAYSTER_HAVE_GL)
  include(${CMAKE_CURRENT_SOURCE_DIR}/gl_agreement.cmake)
  # Start-up: libOSMesa (and LLVM) only in the commands that use real OpenGL.
  add_test(NAME "only the OpenGL commands load libOSMesa"
           COMMAND ${CMAKE_COMMAND} -DRAYSTER=$<TARGET_FILE:rayster>
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/gl_lazy -P
                   ${CMAKE_CURRENT_SOURCE_DIR}/check_gl_lazy.cmake)
  set_tests_properties("only the OpenGL commands load libOSMesa" PROPERTIES LABELS gl)
endif()

# `rayster raycast --warped` against both renderers (tests/warped.cmake).
include(${CMAKE_CURRENT_SOURCE_DIR}/warped.cmake)

# The measured inner loops are vectorized (an optimized build only: -O0 vectorizes nothing).
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  find_program(RAYSTER_OBJDUMP objdump REQUIRED)
  find_program(RAYSTER_NM nm REQUIRED)
  add_test(NAME "inner loops are vectorized (AVX-512 versions)"
           COMMAND ${CMAKE_COMMAND}
                   "-DOBJECTS=$<JOIN:$<TARGET_OBJECTS:rayster_common>,|>|$<JOIN:$<TARGET_OBJECTS:rayster_raster>,|>"
                   -DOBJDUMP=${RAYSTER_OBJDUMP} -DNM=${RAYSTER_NM}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_vectorized.cmake)
  set_tests_properties("inner loops are vectorized (AVX-512 versions)" PROPERTIES LABELS perf)
endif()

# Every C++ source file is formatted with the repository's .clang-format (Debian's clang-format).
find_program(RAYSTER_CLANG_FORMAT clang-format)
if(RAYSTER_CLANG_FORMAT)
  add_test(NAME "sources are clang-formatted"
           COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${RAYSTER_CLANG_FORMAT}
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
endif()

# Every scene file has its entry in scenes/README.md (and no entry names a missing file).
add_test(NAME "scenes README has an entry for every scene"
         COMMAND ${CMAKE_COMMAND} -DSCENES=${PROJECT_SOURCE_DIR}/scenes
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_scenes_readme.cmake)

# The Debian package builds, names its dependencies and works unpacked (check_package.cmake).
find_program(RAYSTER_DPKG_DEB dpkg-deb)
if(RAYSTER_DPKG_DEB)
  add_test(NAME "package: the .deb holds a working rayster"
           COMMAND ${CMAKE_COMMAND} -DCPACK=${CMAKE_CPACK_COMMAND} -DDPKG_DEB=${RAYSTER_DPKG_DEB}
                   -DBUILD=${PROJECT_BINARY_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/package
                   -DVERSION=${PROJECT_VERSION}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_package.cmake)
  set_tests_properties("package: the .deb holds a working rayster" PROPERTIES LABELS package
                       TIMEOUT 600)
endif()

# docs/scene.schema.json matches the loader: every scene is valid, every bad scene that is a
# schema violation is rejected (check_scene_schema.py; Debian's python3-jsonschema).
add_test(NAME "scene schema accepts every scene and rejects the bad ones"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_scene_schema.py)
set_tests_properties("scene schema accepts every scene and rejects the bad ones" PROPERTIES
                     LABELS schema)

# The viewer (`rayster serve`) in a real browser: Debian's chromium driven by Playwright
# (tests/browser/; scripts/bootstrap.sh installs chromium and runs npm ci). The test starts
# the server on a free loopback port and stops it; screenshots go to build/*/browser/.
find_program(RAYSTER_NPX npx)
find_program(RAYSTER_CHROMIUM chromium)
if(RAYSTER_NPX AND RAYSTER_CHROMIUM AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/browser/node_modules/@playwright/test)
  add_test(NAME "viewer in a real browser (Playwright, chromium)"
           COMMAND ${CMAKE_COMMAND} -E env RAYSTER_BINARY=$<TARGET_FILE:rayster>
                   RAYSTER_BROWSER_OUT=${PROJECT_BINARY_DIR}/browser
                   RAYSTER_CHROMIUM=${RAYSTER_CHROMIUM} PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1
                   ${RAYSTER_NPX} playwright test
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/browser)
  set_tests_properties("viewer in a real browser (Playwright, chromium)" PROPERTIES
                       LABELS browser TIMEOUT 1200 RUN_SERIAL ON)
else()
  message(STATUS "Browser tests: off (needs chromium, npx and tests/browser/node_modules: "
                 "scripts/bootstrap.sh installs them)")
endif()
