# Rayster: ray casting and z-buffer rasterization, side by side.
# One build: four libraries (common, raycast, raster, compare), one `rayster` program, the tests.
cmake_minimum_required(VERSION 3.25)
project(Rayster VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# bin/, share/rayster/, share/doc/rayster/ under CMAKE_INSTALL_PREFIX (lower-case, as Debian's)
set(CMAKE_INSTALL_DOCDIR "share/doc/rayster" CACHE PATH "Documentation (DOCDIR)")
include(GNUInstallDirs)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every dependency comes from Debian 12's packages (scripts/bootstrap.sh installs them).
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(glm REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(Catch2 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
# cpp-httplib for `rayster serve` (Debian's libcpp-httplib-dev ships no CMake config, only
# cpp-httplib.pc, whose compile flags (OpenSSL, zlib, Brotli support) change the library's
# class layouts, so they must come from it: PkgConfig::HTTPLIB carries them).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

# Optional: real OpenGL through OSMesa (Debian's libosmesa6-dev; Mesa's llvmpipe), the third
# opinion of `rayster gl`, `rayster compare --with-gl` and `rayster bench raster` (docs/gl.md).
# Everything else builds without it.
option(RAYSTER_GL "Build the OpenGL (OSMesa) reference renderer when OSMesa is found" ON)
set(RAYSTER_HAVE_GL OFF)
if(RAYSTER_GL)
  find_package(PkgConfig)
  if(PkgConfig_FOUND)
    pkg_check_modules(OSMesa IMPORTED_TARGET osmesa)
  endif()
  if(OSMesa_FOUND)
    set(RAYSTER_HAVE_GL ON)
    message(STATUS "OpenGL reference renderer: on (OSMesa ${OSMesa_VERSION})")
  else()
    message(STATUS "OpenGL reference renderer: off (OSMesa not found; apt-get install libosmesa6-dev)")
  endif()
endif()

# Debian 12's OpenImageIOConfig.cmake puts /usr/include/opencv4 into the imported target's
# include directories, and CMake refuses a target whose include directory does not exist.
# OpenImageIO's own headers never need OpenCV, so drop that one entry instead of
# installing OpenCV.
foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
  if(dirs)
    list(FILTER dirs EXCLUDE REGEX "opencv4")
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${dirs}")
  endif()
endforeach()

# Warnings on for our code only (an interface target every Rayster target links).
add_library(rayster_warnings INTERFACE)
target_compile_options(rayster_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local
                                                  -Wno-missing-field-initializers)
option(RAYSTER_WERROR "Treat warnings as errors" OFF)
if(RAYSTER_WERROR)
  target_compile_options(rayster_warnings INTERFACE -Werror)
endif()

# Sanitizers for the asan preset.
option(RAYSTER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(RAYSTER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer harnesses for the fuzz preset (fuzz/; clang only).
option(RAYSTER_FUZZ "Build the libFuzzer harnesses (clang; implies ASan + UBSan)" OFF)
if(RAYSTER_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(RAYSTER_FUZZ)
  # Only the loaders and their harnesses (fuzz/); common/'s vector code is GCC's.
  file(READ ${PROJECT_SOURCE_DIR}/scenes/default.json RAYSTER_DEFAULT_SCENE_JSON)
  configure_file(common/default_scene_json.cpp.in common/default_scene_json.cpp @ONLY)
  add_subdirectory(fuzz)
  return()
endif()

add_subdirectory(common)
add_subdirectory(raycast)
add_subdirectory(raster)
add_subdirectory(compare)
if(RAYSTER_HAVE_GL)
  add_subdirectory(gl)
endif()
add_subdirectory(app)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
add_subdirectory(lectures)  # the `figures` target and the lecture tests (lectures/README.md)

# Installing (README.md, "Installing"): `cmake --install BUILD --prefix P` puts the program in
# P/bin, the example scenes with their textures in P/share/rayster/scenes (the program finds
# them there, common/data_dir.h), the grading script in P/share/rayster/scripts, the docs and lecture notes in P/share/doc/rayster. app/ and
# lectures/ install their own parts.
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rayster/scenes)
install(PROGRAMS scripts/grade.sh DESTINATION ${CMAKE_INSTALL_DATADIR}/rayster/scripts)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)

# The Debian package: `cpack -G DEB` in the build folder makes rayster_VERSION_ARCH.deb, whose
# Depends dpkg-shlibdeps computes from the libraries the program links (Embree, TBB,
# OpenImageIO, fmt, ...; OSMesa, which it opens at run time, is added by name), so
# `apt-get install ./rayster_*.deb` pulls them in.
# tests/check_package.cmake builds and checks it (label package).
set(CPACK_PACKAGE_NAME rayster)
set(CPACK_PACKAGE_VENDOR "Rayster")
set(CPACK_PACKAGE_CONTACT "Rayster maintainers <rayster@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "ray casting and z-buffer rasterization side by side, for teaching")
set(CPACK_PACKAGE_DESCRIPTION
    "Rayster renders one scene with an Embree ray caster and a projective z-buffer rasterizer "
    "that share everything else, and proves pixel by pixel that they agree. It grades "
    "students' renderers against the same scenes (rayster compare --against).")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# libOSMesa is opened with dlopen (gl/gl_api.h), so dpkg-shlibdeps does not see it: named here.
if(RAYSTER_HAVE_GL)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "libosmesa6")
endif()
include(CPack)
