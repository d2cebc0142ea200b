# raycast/: see raycast/README.md.
file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rayster_raycast STATIC ${SOURCES})
target_link_libraries(rayster_raycast PUBLIC rayster_common embree PRIVATE rayster_warnings)
