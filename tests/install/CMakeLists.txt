# An installed talus (cmake --install) finds its plot script under <prefix>/share/talus.
add_test(NAME install_plot
         COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
                 -DDECK=${CMAKE_SOURCE_DIR}/tests/decks/good/tiny_run.yaml "-DLIBDIRS=${Trilinos_LIBRARY_DIRS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_plot.cmake)
set_tests_properties(install_plot PROPERTIES LABELS unit ENVIRONMENT "${TALUS_TEST_ENV}")
