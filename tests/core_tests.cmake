# Deck-level tests of the dry engine and the column (run through the talus CLI).

# Every deck in inputs/ passes `talus check`.
file(GLOB_RECURSE TALUS_INPUT_DECKS ${CMAKE_SOURCE_DIR}/inputs/*.yaml)
foreach(deck ${TALUS_INPUT_DECKS})
  file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR}/inputs ${deck})
  string(REGEX REPLACE "[/.]" "_" tname ${rel})
  talus_deck_test(check_${tname} DECK ${deck} EXPECT_RC 0 REGEX "ok" LABELS unit)
endforeach()

# Validation decks run to completion (label physics): each asserts its own numbers
# through tests/check_summary.cmake.
function(talus_deck_run name deck)
  cmake_parse_arguments(T "" "" "CHECKS;LABELS;SETS" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/out/${name})
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> -DDECK=${deck} -DOUT=${out}
                   "-DSETS=${T_SETS}" "-DCHECKS=${T_CHECKS}" -P ${CMAKE_SOURCE_DIR}/tests/check_summary.cmake)
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "${TALUS_TEST_ENV}")
endfunction()

# Determinism: the same column with 1 and 2 threads ends in the same state, bit for bit.
add_test(NAME determinism_threads
         COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> -DDECK=${CMAKE_SOURCE_DIR}/tests/decks_ok/tiny_column.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/determinism -P ${CMAKE_SOURCE_DIR}/tests/determinism.cmake)
set_tests_properties(determinism_threads PROPERTIES LABELS "physics;regression" ENVIRONMENT "${TALUS_TEST_ENV}")

# Restart: interrupted (max_wall_time) then resumed equals one uninterrupted run.
add_test(NAME restart_equals_uninterrupted
         COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> -DDECK=${CMAKE_SOURCE_DIR}/tests/decks_ok/tiny_column.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/restart -P ${CMAKE_SOURCE_DIR}/tests/restart.cmake)
set_tests_properties(restart_equals_uninterrupted PROPERTIES LABELS "regression" ENVIRONMENT "${TALUS_TEST_ENV}")

# Runout grows with H0/L0 (two tiny columns).
add_test(NAME runout_grows_with_aspect_ratio
         COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> -DDECK=${CMAKE_SOURCE_DIR}/tests/decks_ok/tiny_column.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/runout -P ${CMAKE_SOURCE_DIR}/tests/runout_trend.cmake)
set_tests_properties(runout_grows_with_aspect_ratio PROPERTIES LABELS "physics" ENVIRONMENT "${TALUS_TEST_ENV}")

# Sample porosity within the paper's ranges (section II): 0.237 +/- 0.014 for random
# orientations, 0.207 +/- 0.017 for oriented columns (sample stages only).
talus_deck_run(sample_porosity_random ${CMAKE_SOURCE_DIR}/tests/decks_ok/wide_column.yaml
               SETS column/max_time=0.001 CHECKS sample.porosity:0.223:0.251 LABELS physics)
talus_deck_run(sample_porosity_oriented ${CMAKE_SOURCE_DIR}/tests/decks_ok/wide_column.yaml
               SETS column/max_time=0.001 column/orientation=oriented column/theta0=0
               CHECKS sample.porosity:0.190:0.224 LABELS physics)

# The theta0 = 0 brick-wall column barely collapses; the random one does.
add_test(NAME brick_wall_barely_collapses
         COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> -DDECK=${CMAKE_SOURCE_DIR}/tests/decks_ok/wide_column.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/brick -P ${CMAKE_SOURCE_DIR}/tests/brick_wall.cmake)
set_tests_properties(brick_wall_barely_collapses PROPERTIES LABELS "physics" ENVIRONMENT "${TALUS_TEST_ENV}")

# Stored reference values of a small column (tests/regression/); regenerate with
# TALUS_REGENERATE=1 ctest -R regression_tiny_column.
add_test(NAME regression_tiny_column
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/regression.py --talus $<TARGET_FILE:talus>
                 --deck ${CMAKE_SOURCE_DIR}/tests/decks_ok/tiny_column.yaml
                 --reference ${CMAKE_SOURCE_DIR}/tests/regression/tiny_column.json
                 --out ${CMAKE_CURRENT_BINARY_DIR}/out/regression_tiny)
set_tests_properties(regression_tiny_column PROPERTIES LABELS "regression" ENVIRONMENT "${TALUS_TEST_ENV}")

# The deck reference in docs/ is the schema's own output.
add_test(NAME decks_doc_up_to_date
         COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> -DDOC=${CMAKE_SOURCE_DIR}/docs/decks.md
                 -P ${CMAKE_SOURCE_DIR}/tests/decks_doc.cmake)
set_tests_properties(decks_doc_up_to_date PROPERTIES LABELS "unit" ENVIRONMENT "${TALUS_TEST_ENV}")

# The same sample released dry and in water: the immersed column runs out less.
add_test(NAME immersed_runout_below_dry
         COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> -DDECK_dry=${CMAKE_SOURCE_DIR}/tests/decks_ok/wide_column.yaml
                 -DDECK_immersed=${CMAKE_SOURCE_DIR}/tests/decks_ok/wide_immersed.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/immersed -P ${CMAKE_SOURCE_DIR}/tests/immersed_vs_dry.cmake)
set_tests_properties(immersed_runout_below_dry PROPERTIES LABELS "physics;coupling" ENVIRONMENT "${TALUS_TEST_ENV}")

# The coupled loop is deterministic too: the tiny column in water on 1 and 2 threads.
add_test(NAME determinism_threads_immersed
         COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> -DDECK=${CMAKE_SOURCE_DIR}/tests/decks_ok/tiny_immersed.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/determinism_immersed -P ${CMAKE_SOURCE_DIR}/tests/determinism.cmake)
set_tests_properties(determinism_threads_immersed PROPERTIES LABELS "physics;regression;coupling" ENVIRONMENT "${TALUS_TEST_ENV}")

# The immersed column on 2 ranks (distributed fluid) ends as on 1.
add_test(NAME immersed_same_on_two_ranks
         COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> "-DMPIRUN=${TALUS_MPIRUN}"
                 -DDECK=${CMAKE_SOURCE_DIR}/tests/decks_ok/tiny_immersed.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/immersed_ranks -P ${CMAKE_SOURCE_DIR}/tests/immersed_ranks.cmake)
set_tests_properties(immersed_same_on_two_ranks PROPERTIES LABELS "physics;coupling;mpi" ENVIRONMENT "${TALUS_TEST_ENV}")
