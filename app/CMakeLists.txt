# The one command-line program: `rayster` with subcommands (app/main.cpp lists them).
file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rayster ${SOURCES})
target_link_libraries(rayster PRIVATE rayster_common rayster_raycast rayster_raster rayster_compare
                      CLI11::CLI11 rayster_warnings)
set_target_properties(rayster PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
