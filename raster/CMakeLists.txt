# raster/: see raster/README.md.
file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rayster_raster STATIC ${SOURCES})
target_link_libraries(rayster_raster PUBLIC rayster_common PRIVATE rayster_warnings)
# The z-buffer loop's numbers (edge values, z, the resolved Hit) must be the same in the
# reference loop and in every version of the fast one (AVX-512, AVX2, baseline): no fused
# multiply-adds that one version would form and another would not (docs/performance.md).
set_source_files_properties(reference.cpp rasterize.cpp setup.cpp zbuffer.cpp PROPERTIES
                            COMPILE_OPTIONS "-ffp-contract=off")
