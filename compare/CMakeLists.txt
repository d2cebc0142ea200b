# compare/: see compare/README.md.
file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(SOURCES)
  add_library(rayster_compare STATIC ${SOURCES})
  target_link_libraries(rayster_compare PUBLIC rayster_common rayster_raycast rayster_raster
                        PRIVATE rayster_warnings)
else()
  add_library(rayster_compare INTERFACE)
  target_link_libraries(rayster_compare INTERFACE rayster_common rayster_raycast rayster_raster)
endif()
