# Runs the coupling hash test with 1 and 2 threads; the hashes must be equal.
foreach(t 1 2)
  execute_process(COMMAND ${EXE} --gtest_filter=CouplingDeterminism.* --kokkos-threads=${t}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "run with ${t} threads failed (${rc}): ${o}${e}")
  endif()
  string(REGEX MATCH "coupling_hash ([0-9a-f]+)" m "${o}")
  set(hash_${t} ${CMAKE_MATCH_1})
endforeach()
message(STATUS "1 thread: ${hash_1}; 2 threads: ${hash_2}")
if(NOT hash_1 OR NOT hash_1 STREQUAL hash_2)
  message(FATAL_ERROR "coupling outputs differ between 1 and 2 threads")
endif()
