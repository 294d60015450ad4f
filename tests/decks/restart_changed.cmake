# `--restart` with a deck that changed since the checkpointed run: refused with exit 2 naming
# each changed key with both values, the folder untouched (its checkpoint and deck.yaml the
# same bytes); the keys that only say how long the run goes and what it writes (run/*,
# column/max_time) may change, and the run resumes.
include(${CMAKE_CURRENT_LIST_DIR}/../summary.cmake)
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${TALUS} run ${DECK} --out ${OUT} --quiet --set run/max_steps=50 RESULT_VARIABLE rc)
if(NOT rc EQUAL 3)
  message(FATAL_ERROR "the first run should stop at run/max_steps with a checkpoint (exit 3), got ${rc}")
endif()
file(SHA256 ${OUT}/checkpoint.h5 ck0)
file(SHA256 ${OUT}/deck.yaml dk0)
execute_process(COMMAND ${TALUS} run ${DECK} --out ${OUT} --quiet --restart --set nscd/dt=5e-4 --set physics/friction_grain=0.5
                RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
set(want "^talus: deck [^ ]*: --restart with a deck that changed since [^ ]*/deck[.]yaml: key 'nscd/dt' was 0[.]001, now 0[.]0005; key 'physics/friction_grain' was 0[.]9, now 0[.]5 [(]only run/[*], column/max_time and column/sample_dir may change; run without --restart to start afresh[)]\n$")
if(NOT rc EQUAL 2 OR NOT "${o}${e}" MATCHES "${want}")
  message(FATAL_ERROR "a changed deck on --restart: exit ${rc}, '${o}${e}'")
endif()
file(SHA256 ${OUT}/checkpoint.h5 ck1)
file(SHA256 ${OUT}/deck.yaml dk1)
if(NOT ck0 STREQUAL ck1 OR NOT dk0 STREQUAL dk1)
  message(FATAL_ERROR "the refused restart changed the folder")
endif()
talus_run("a restart changing run/* only" run ${DECK} --out ${OUT} --quiet --restart --set run/progress_every=1)
file(READ ${OUT}/log.txt log)
if(NOT log MATCHES "resumed from")
  message(FATAL_ERROR "the restart with run/max_steps changed did not resume")
endif()
message(STATUS "changed deck refused, run/* allowed")
