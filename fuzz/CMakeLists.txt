# fuzz/: libFuzzer harnesses (the `fuzz` preset: Debian's clang, ASan + UBSan). Each harness
# feeds one input to one parser and fails on anything but a clean result or an InputError.
# Run them with scripts/bootstrap.sh fuzz (docs/hardening.md).
#
# The loaders are built again here from their own sources: the rest of rayster_common (the
# fragment stage's vector code) is written for GCC and is not what the harnesses test.
set(RAYSTER_FUZZ_SOURCES camera.cpp error.cpp input_file.cpp math.cpp memory_budget.cpp mesh.cpp
                         obj_loader.cpp polygon.cpp ray_loader.cpp ray_syntax.cpp scene.cpp
                         scene_numbers.cpp scene_loader.cpp scene_overrides.cpp shapes.cpp
                         teapot.cpp texture.cpp)
list(TRANSFORM RAYSTER_FUZZ_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/common/)
add_library(rayster_fuzz_loaders STATIC ${RAYSTER_FUZZ_SOURCES}
            ${PROJECT_BINARY_DIR}/common/default_scene_json.cpp)
target_include_directories(rayster_fuzz_loaders PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(rayster_fuzz_loaders PUBLIC GLM_FORCE_XYZW_ONLY)
target_link_libraries(rayster_fuzz_loaders
  PUBLIC glm::glm TBB::tbb OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE tinyobjloader::tinyobjloader)

set(RAYSTER_FUZZERS fuzz_scene_json fuzz_obj fuzz_ray fuzz_set fuzz_request)
foreach(name ${RAYSTER_FUZZERS})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE rayster_fuzz_loaders)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
# The viewer's request parsing alone (no server, no renderers): app/serve_request.cpp.
target_sources(fuzz_request PRIVATE ${PROJECT_SOURCE_DIR}/app/serve_request.cpp)
add_custom_target(fuzzers DEPENDS ${RAYSTER_FUZZERS})
