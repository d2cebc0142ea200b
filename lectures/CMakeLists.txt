# lectures/: the lecture notes and their figures (lectures/README.md).
#
#   cmake --build BUILD --target figures    regenerates every figure into lectures/figures/NN/
#
# and three kinds of test (label "lectures"):
#   lecture figures match the committed ones   regenerate into a temporary folder, compare
#                                              each PNG with the committed one (tolerance in
#                                              tests/check_figures.py), report missing / extra
#   lecture NOTE commands run                  every ```sh command of the note runs (exit 0)
#   lecture code markers exist                 every source file a note links carries the
#                                              note's `// lecture NN:` marker(s); a fast file
#                                              (first line "// Must equal REFERENCE ...")
#                                              carries none and is linked after its reference
# The figures use Debian's python3 with python3-matplotlib and python3-openimageio.
set(RAYSTER_FIGURE_PYTHON "/usr/bin/python3" CACHE FILEPATH
    "Python with matplotlib and OpenImageIO for the lecture figures (Debian's)")

add_custom_target(figures
  COMMAND ${RAYSTER_FIGURE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/figures/make_figures.py
          --rayster $<TARGET_FILE:rayster>
  DEPENDS rayster
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Regenerating the lecture figures (lectures/figures/NN/*.png)"
  USES_TERMINAL)

if(BUILD_TESTING)
  add_test(NAME "lecture figures match the committed ones"
           COMMAND ${RAYSTER_FIGURE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_figures.py
                   --rayster $<TARGET_FILE:rayster>)
  set_tests_properties("lecture figures match the committed ones" PROPERTIES
                       LABELS "lectures" TIMEOUT 900)

  file(GLOB RAYSTER_NOTES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/[0-9][0-9]-*.md)
  foreach(note ${RAYSTER_NOTES})
    get_filename_component(name ${note} NAME_WE)
    add_test(NAME "lecture ${name} commands run"
             COMMAND ${RAYSTER_FIGURE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_notes.py
                     commands --rayster $<TARGET_FILE:rayster> ${note})
    set_tests_properties("lecture ${name} commands run" PROPERTIES LABELS "lectures" TIMEOUT 600)
  endforeach()
  add_test(NAME "lecture code markers exist"
           COMMAND ${RAYSTER_FIGURE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_notes.py
                   markers ${RAYSTER_NOTES} ${CMAKE_CURRENT_SOURCE_DIR}/README.md)
  set_tests_properties("lecture code markers exist" PROPERTIES LABELS "lectures")
endif()

# Installed with the docs: the notes and their figures (share/doc/rayster/lectures/).
file(GLOB RAYSTER_LECTURE_NOTES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.md)
install(FILES ${RAYSTER_LECTURE_NOTES} DESTINATION ${CMAKE_INSTALL_DOCDIR}/lectures)
install(DIRECTORY figures/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/lectures/figures
        FILES_MATCHING PATTERN "*.png")
