# Runout grows with the aspect ratio: the same small column at H0/L0 = 0.5 and 2.
set(prev -1)
include(${CMAKE_CURRENT_LIST_DIR}/summary.cmake)
foreach(a 0.5 2)
  talus_run("run at H0/L0 = ${a}" run ${DECK} --out ${OUT}_a${a} --quiet --set column/aspect_ratio=${a})
  summary_value(${OUT}_a${a} collapse.runout r)
  message(STATUS "H0/L0 = ${a}: (Lf - L0)/L0 = ${r}")
  if(NOT r GREATER prev)
    message(FATAL_ERROR "runout did not grow with the aspect ratio: ${r} after ${prev}")
  endif()
  set(prev ${r})
endforeach()
# Lube et al. (2005): (Lf - L0)/L0 ~ 1.2 a below a = 1.8; at a = 2 at least 1.5 (and the
# short column above 0.2).
if(prev LESS 1.5)
  message(FATAL_ERROR "runout at H0/L0 = 2 is ${prev}, expected > 1.5")
endif()
