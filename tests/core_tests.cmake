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
