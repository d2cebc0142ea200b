file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rayster_compare STATIC ${SOURCES})
target_link_libraries(rayster_compare PUBLIC rayster_common PRIVATE rayster_warnings)
target_link_libraries(rayster_compare PUBLIC rayster_raycast rayster_raster)
