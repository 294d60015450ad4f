# Runs DECK (with SETS as --set overrides) and checks summary.json numbers.
# CHECKS: list of "key:lo:hi" (the value must lie in [lo, hi]).
include(${CMAKE_CURRENT_LIST_DIR}/summary.cmake)
set(args run ${DECK} --out ${OUT} --quiet)
foreach(s ${SETS})
  list(APPEND args --set ${s})
endforeach()
talus_run("run" ${args})
foreach(c ${CHECKS})
  parse_range(${c} key lo hi)
  summary_value(${OUT} ${key} v)
  expect_in_range(${key} "${v}" ${lo} ${hi})
endforeach()
