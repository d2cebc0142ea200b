# raster/: see raster/README.md.
file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rayster_raster STATIC ${SOURCES})
target_link_libraries(rayster_raster PUBLIC rayster_common PRIVATE rayster_warnings)
