# Every deck of inputs/ is run, shortened (run_input_deck.py says how and why), and its
# summary checked (label decks). A new deck gets its test at the next configure.
file(GLOB_RECURSE TALUS_RUN_DECKS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/inputs/*.yaml)
list(FILTER TALUS_RUN_DECKS EXCLUDE REGEX "/inputs/study/")  # study descriptions, not decks (tests/study)
foreach(deck ${TALUS_RUN_DECKS})
  file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR}/inputs ${deck})
  string(REGEX REPLACE "[/.]" "_" tname ${rel})
  add_test(NAME run_input_${tname}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_input_deck.py --talus $<TARGET_FILE:talus>
                   --deck ${deck} --out ${CMAKE_CURRENT_BINARY_DIR}/out/${tname})
  set_tests_properties(run_input_${tname} PROPERTIES LABELS decks ENVIRONMENT "${TALUS_TEST_ENV}" TIMEOUT 300)
endforeach()

# ... and none is left out: every deck under inputs/ has its run_input_ test in this build.
add_test(NAME run_input_every_deck
         COMMAND ${CMAKE_COMMAND} -DCTEST=${CMAKE_CTEST_COMMAND} -DBUILD=${CMAKE_BINARY_DIR}
                 -DINPUTS=${CMAKE_SOURCE_DIR}/inputs -P ${CMAKE_CURRENT_SOURCE_DIR}/every_deck.cmake)
set_tests_properties(run_input_every_deck PROPERTIES LABELS "decks;unit")
