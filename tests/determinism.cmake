# Runs DECK with 1 and 2 threads (SETS: "key=value|key=value" overrides, optional); the
# final states must be identical bit for bit.
include(${CMAKE_CURRENT_LIST_DIR}/summary.cmake)
set_args("${SETS}" sets)
foreach(t 1 2)
  talus_run("run with ${t} threads" run ${DECK} --out ${OUT}_t${t} --quiet --kokkos-threads=${t} ${sets})
  summary_value(${OUT}_t${t} state_hash hash_${t})
  summary_value(${OUT}_t${t} steps steps_${t})
endforeach()
message(STATUS "1 thread: ${hash_1} after ${steps_1} steps; 2 threads: ${hash_2} after ${steps_2} steps")
if(NOT hash_1 OR NOT hash_1 STREQUAL hash_2 OR NOT steps_1 STREQUAL steps_2)
  message(FATAL_ERROR "trajectories differ between 1 and 2 threads")
endif()
