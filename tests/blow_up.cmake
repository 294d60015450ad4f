# The blow-up guard: a grain faster than run/max_grain_speed, an interpenetration beyond
# run/max_overlap, a non-finite state each stop the run with exit 1 and a message naming
# the step, the quantity and the grain; the last good checkpoint stays and --restart from
# it runs on. DECKS: the free-fall and overlapping-pair decks.
include(${CMAKE_CURRENT_LIST_DIR}/summary.cmake)

# 1. Free fall: v = g t passes 1 m/s at t = 0.102 s; checkpoints every 0.02 s until then.
expect_blow_up("speed" ${OUT}_speed "speed 1\\.0[0-9]* m/s above run/max_grain_speed = 1 m/s: grain 0 at \\("
               ${FREE_FALL} --set run/max_grain_speed=1 --set run/checkpoint_every=0.02)
if(NOT EXISTS ${OUT}_speed/checkpoint.h5)
  message(FATAL_ERROR "speed: the last good checkpoint is missing")
endif()
execute_process(COMMAND ${TALUS} run ${FREE_FALL} --out ${OUT}_speed --quiet --restart
                RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "restart from the last good checkpoint failed (${rc}): ${o}${e}")
endif()
file(READ ${OUT}_speed/log.txt log)
if(NOT log MATCHES "resumed from [^\n]*checkpoint.h5 at t = 0\\.1[0-9]* s")
  message(FATAL_ERROR "the restart did not resume from the checkpoint: ${log}")
endif()
summary_value(${OUT}_speed time t)
if(t LESS 0.4995)
  message(FATAL_ERROR "the resumed free fall ended at t = ${t}, not 0.5 s")
endif()

# 2. Two disks 60 % of a diameter into each other, the limit at half a diameter.
expect_blow_up("overlap" ${OUT}_overlap
               "interpenetration 0\\.012[0-9]* m \\(0\\.6[0-9]* of the smallest disk diameter\\) above run/max_overlap; deepest contact of the last sub-step: 0\\.012[0-9]* m, between grain 0 and grain 1 at"
               ${OVERLAPPING_PAIR})
# ... and the same deck runs with the guard off.
talus_run("overlap, guard off" run ${OVERLAPPING_PAIR} --out ${OUT}_overlap_off --quiet --set run/max_overlap=0)

# 3. A gravity no state survives: the velocity overflows after a few steps.
expect_blow_up("non-finite" ${OUT}_huge "non-finite or huge position or velocity of grain 0 at"
               ${FREE_FALL} --set "physics/gravity=[0.0, -1e300]" --set run/max_grain_speed=0)
