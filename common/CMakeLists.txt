# common/: everything both renderers share (docs/conventions.md, "The hand-over").
file(GLOB RAYSTER_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# The built-in default scene: scenes/default.json compiled into the program.
file(READ ${PROJECT_SOURCE_DIR}/scenes/default.json RAYSTER_DEFAULT_SCENE_JSON)
configure_file(default_scene_json.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_scene_json.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/default.json)

add_library(rayster_common STATIC ${RAYSTER_COMMON_SOURCES}
            ${CMAKE_CURRENT_BINARY_DIR}/default_scene_json.cpp)
target_include_directories(rayster_common PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(rayster_common PUBLIC GLM_FORCE_XYZW_ONLY RAYSTER_VERSION="${PROJECT_VERSION}")
# Only data_dir.cpp needs the source tree's path; kept off every other file so that two checkouts
# of the same sources compile to the same objects (ccache shares them).
set_source_files_properties(data_dir.cpp PROPERTIES COMPILE_DEFINITIONS
                            "RAYSTER_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
target_link_libraries(rayster_common
  PUBLIC glm::glm TBB::tbb OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE tinyobjloader::tinyobjloader rayster_warnings)
# The shading math never reads errno or traps on floating-point exceptions; telling the compiler
# lets it inline and vectorize sqrt and friends (same results, measured in docs/performance.md).
target_compile_options(rayster_common PRIVATE -fno-math-errno -fno-trapping-math)
# Unfused, so that every blended varying and the N AOV are bit-identical in the batch and in
# the one-fragment path (tests/test_render_buffers.cpp); 512-bit vectors in the AVX-512 version
# for the 16-fragment blends. Why each flag: docs/performance.md, "fragment_stage_batch.cpp".
set_source_files_properties(fragment_stage.cpp fragment_stage_batch.cpp PROPERTIES COMPILE_OPTIONS
                            "-ffp-contract=off;-mprefer-vector-width=512")
