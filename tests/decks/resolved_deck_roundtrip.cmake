# `talus run DECK --out DIR` then `talus check DIR/deck.yaml`: the resolved deck a
# run writes must be a valid deck that keeps every value exactly, and writing it
# must not print anything on stdout.
# cmake -DTALUS=exe -DDECK=good/tiny_run.yaml -DOUT=dir -P resolved_deck_roundtrip.cmake
cmake_minimum_required(VERSION 3.18)
if(NOT TALUS OR NOT DECK OR NOT OUT)
  message(FATAL_ERROR "resolved_deck_roundtrip.cmake: -DTALUS, -DDECK and -DOUT are required")
endif()
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${TALUS}" --kokkos-threads=1 run "${DECK}" --out "${OUT}/run" --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(report "--- stdout ---\n${out}\n--- stderr ---\n${err}\n")
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/run/deck.yaml")
  message(FATAL_ERROR "talus run ${DECK}: exit code ${rc}, expected 0 and ${OUT}/run/deck.yaml\n${report}")
endif()
set(fail "")
if(out MATCHES "Warning: yaml stream format flags")
  set(fail "${fail}writing deck.yaml printed the Teuchos format warning on stdout\n")
endif()
file(READ "${OUT}/run/deck.yaml" resolved)
if(NOT resolved MATCHES "friction_grain: 0[.]123456789")
  string(REGEX MATCH "friction_grain: [^\n]*" got "${resolved}")
  set(fail "${fail}deck.yaml does not keep physics/friction_grain = 0.123456789 (has '${got}')\n")
endif()
execute_process(COMMAND "${TALUS}" check "${OUT}/run/deck.yaml"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out2 ERROR_VARIABLE err2)
if(NOT rc EQUAL 0)
  set(fail "${fail}talus check ${OUT}/run/deck.yaml: exit code ${rc}\n${out2}\n${err2}\n")
endif()
if(fail)
  message("${report}")
  message(FATAL_ERROR "${fail}")
endif()
message(STATUS "resolved deck.yaml: valid and exact")
