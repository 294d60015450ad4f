# An interrupted run resumed from its checkpoint ends exactly as an uninterrupted one, with
# the same state hash and the same run totals
# (SETS: optional "key=value|key=value" overrides for every run; MPIRUN, the '|'-separated
# launcher with its rank flag, and NP: every run on NP ranks, one thread each).
# FLUID (an immersed deck): the fluid's hash must agree too, a second stop one step after
# the late one lands between two fluid steps when a fluid step spans several grain steps,
# and with H5EDIT (tests/h5_edit) the checkpoint of the collapse stripped of its fluid
# state (as an older talus wrote it) is refused with exit 2. EXTRA_STOPS: more stops.
include(${CMAKE_CURRENT_LIST_DIR}/summary.cmake)
set_args("${SETS}" sets)
set(talus ${TALUS})
if(MPIRUN)
  string(REPLACE "|" ";" talus "${MPIRUN}")
  list(APPEND talus ${NP} ${TALUS})
  list(APPEND sets --kokkos-threads=1)
endif()
set(hashes state_hash)
# The run totals (Simulation::for_each_total) travel in the checkpoint: a total the
# checkpoint forgets restarts from 0 and the resumed summary differs.
list(APPEND hashes nscd.total_iterations nscd.mean_iterations nscd.max_iterations_seen nscd.max_penetration
     nscd.max_contacts nscd.splits nscd.unconverged_steps nscd.cycles nscd.projected_contacts
     nscd.worst_unconverged_error nscd.max_overlap removal.grains removal.mass removal.energy
     nscd.slept nscd.woke nscd.sleep_resolves nscd.most_asleep
     # The energy balance and the overlap report (sim/records.hpp) travel in it too.
     energy.E0 energy.Ep0 energy.M0 energy.Ed_min energy.Ed_final overlap.max
     # A resumed run builds what the uninterrupted one did (no second engine, mesh or solver).
     model.grain_engines model.meshes model.fluid_solvers model.couplers)
if(FLUID)
  list(APPEND hashes fluid.state_hash)
endif()
execute_process(COMMAND ${talus} run ${DECK} --out ${OUT}_full --quiet ${sets} RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "uninterrupted run failed (${rc}): ${o}${e}")
endif()
# Stop once in the sample stages and once late in the collapse (90 % of the steps).
summary_value(${OUT}_full steps steps)
math(EXPR late "${steps} * 9 / 10")
set(stops 900 ${late})
# EXTRA_STOPS: '|'-separated steps, e.g. one in each settling stage of the deck.
if(EXTRA_STOPS)
  string(REPLACE "|" ";" extra "${EXTRA_STOPS}")
  list(APPEND stops ${extra})
endif()
if(FLUID)
  math(EXPR late1 "${late} + 1")
  list(APPEND stops ${late1})
endif()
foreach(stop ${stops})
  file(REMOVE_RECURSE ${OUT}_${stop})
  execute_process(COMMAND ${talus} run ${DECK} --out ${OUT}_${stop} --quiet ${sets} --set run/max_steps=${stop}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL 3 OR NOT EXISTS ${OUT}_${stop}/checkpoint.h5)
    message(FATAL_ERROR "the stopped run should exit 3 with a checkpoint (got ${rc}): ${o}${e}")
  endif()
  file(READ ${OUT}_${stop}/log.txt log)
  string(FIND "${log}" "release at" released)
  list(FIND extra ${stop} is_extra)
  if(stop GREATER_EQUAL late AND released EQUAL -1)
    message(FATAL_ERROR "the run stopped after ${stop} steps should be in the collapse")
  endif()
  if((stop EQUAL 900 OR NOT is_extra EQUAL -1) AND NOT released EQUAL -1)
    message(FATAL_ERROR "the run stopped after ${stop} steps should be in the sample stages")
  endif()
  if(FLUID AND H5EDIT AND stop EQUAL late)
    file(REMOVE_RECURSE ${OUT}_old)
    file(COPY ${OUT}_${stop}/ DESTINATION ${OUT}_old)
    execute_process(COMMAND ${H5EDIT} ${OUT}_old/checkpoint.h5 unlink fluid RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "cannot strip the fluid state from the checkpoint (${rc})")
    endif()
    execute_process(COMMAND ${talus} run ${DECK} --out ${OUT}_old --quiet ${sets} --restart
                    RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
    string(FIND "${o}${e}" "holds no fluid state" named)
    if(NOT rc EQUAL 2 OR named EQUAL -1)
      message(FATAL_ERROR "a checkpoint of the collapse without fluid state should be refused (exit 2), got ${rc}: ${o}${e}")
    endif()
  endif()
  execute_process(COMMAND ${talus} run ${DECK} --out ${OUT}_${stop} --quiet ${sets} --restart
                  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "resumed run failed (${rc}): ${o}${e}")
  endif()
  foreach(key ${hashes})
    foreach(run full ${stop})
      summary_value(${OUT}_${run} ${key} hash_${run})
    endforeach()
    message(STATUS "stop at ${stop}: ${key} full ${hash_full}, resumed ${hash_${stop}}")
    if(NOT hash_full STREQUAL hash_${stop})
      message(FATAL_ERROR "resumed run (stopped after ${stop} steps) differs from the uninterrupted one (${key})")
    endif()
  endforeach()
  file(READ ${OUT}_full/series.csv a)
  file(READ ${OUT}_${stop}/series.csv b)
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "series.csv of the resumed run (stopped after ${stop} steps) differs")
  endif()
endforeach()
