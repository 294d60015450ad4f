# The energy guard: a coupled scheme that diverges with every grain below run/max_grain_speed
# (one fluid step per 10 grain steps on the 406-grain immersed column with the drag held over
# them, fluid/grain_drag: held, explicit over 2 ms: it pumps energy into the pack,
# docs/coupling.md "Fluid step"; the refreshed drag is stable there) stops at the first series row
# where E_d < -run/max_energy_gain E_p(0), exit 1, naming the step and the fastest grain, and
# its last checkpoint (written every 0.5 s) stays readable. Without the guard the first case of
# this test (before the release scaled its warm start) went on for more than 16 CPU minutes.
include(${CMAKE_CURRENT_LIST_DIR}/summary.cmake)
expect_blow_up("energy" ${OUT}
               "energy injected, E_d = -[0-9.]+ E_p\\(0\\) below -run/max_energy_gain = -1 E_p\\(0\\); fastest grain [0-9]+ at \\("
               ${DECK} --set fluid/dt=2e-3 --set fluid/grain_drag=held --set run/checkpoint_every=0.5)
# The checkpoint is the last good one: it resumes (and diverges again the same way).
execute_process(COMMAND ${TALUS} run ${DECK} --out ${OUT} --quiet --restart --set fluid/dt=2e-3 --set fluid/grain_drag=held --set run/checkpoint_every=0.5
                RESULT_VARIABLE rc2 OUTPUT_VARIABLE o2 ERROR_VARIABLE e2 TIMEOUT 300)
string(REGEX MATCH "blow-up at t = [0-9.]+ s \\(step [0-9]+" first "${blow_up_message}")
string(REGEX MATCH "blow-up at t = [0-9.]+ s \\(step [0-9]+" again "${o2}${e2}")
file(READ ${OUT}/log.txt log)
if(NOT rc2 EQUAL 1 OR NOT log MATCHES "resumed from" OR NOT first STREQUAL again)
  message(FATAL_ERROR "the restart from the last checkpoint should reach the same blow-up (${first}), got ${rc2}: ${again} ${o2}${e2}")
endif()
message(STATUS "${first}; resumed from the checkpoint: ${again}")
