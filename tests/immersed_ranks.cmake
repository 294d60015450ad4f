# An immersed column on 2 MPI ranks (fluid distributed, grains replicated) ends as on 1:
# the fluid differs by solver round-off only, so the runout agrees to 1e-6.
include(${CMAKE_CURRENT_LIST_DIR}/summary.cmake)
string(REPLACE "|" ";" MPIRUN "${MPIRUN}")  # the launcher, '|'-separated
foreach(np 1 2)
  execute_process(COMMAND ${MPIRUN} ${np} ${TALUS} run ${DECK} --out ${OUT}_np${np} --quiet --kokkos-threads=1
                  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "run on ${np} rank(s) failed (${rc}): ${o}${e}")
  endif()
  foreach(key collapse.runout collapse.Hf fluid.steps)
    summary_value(${OUT}_np${np} ${key} np${np}_${key})
  endforeach()
  message(STATUS "${np} rank(s): runout ${np${np}_collapse.runout}, Hf ${np${np}_collapse.Hf}, "
                 "${np${np}_fluid.steps} fluid steps")
endforeach()
if(NOT np1_fluid.steps EQUAL np2_fluid.steps)
  message(FATAL_ERROR "different numbers of fluid steps on 1 and 2 ranks")
endif()
foreach(key collapse.runout collapse.Hf)
  # |a - b| <= 1e-6 (|a| + 1e-3); CMake has no decimal arithmetic.
  execute_process(COMMAND /usr/bin/python3 -c "import sys; a, b = float('${np1_${key}}'), float('${np2_${key}}'); sys.exit(0 if abs(a - b) <= 1e-6 * (abs(a) + 1e-3) else 1)"
                  RESULT_VARIABLE close)
  if(NOT close EQUAL 0)
    message(FATAL_ERROR "${key} differs between 1 and 2 ranks: ${np1_${key}} vs ${np2_${key}}")
  endif()
endforeach()
