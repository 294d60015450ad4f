# Planted physics bugs (docs/reliability.md "Planted physics bugs"): each mutation of
# tests/mutants/mutants.py applied to a copy of the tree, rebuilt, and the physics,
# regression, coupling and fluid tests run until one fails; every mutation must be caught.
# Label slow: about an hour on 2 cores (a rebuild per mutation), run by hand or by
# `ctest -L slow -R mutants`.
add_test(NAME mutants_caught
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mutants.py --work ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(mutants_caught PROPERTIES LABELS slow TIMEOUT 14400 ENVIRONMENT "${TALUS_TEST_ENV}")
