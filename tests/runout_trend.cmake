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
# At H0/L0 = 2 within the tiny column's seed band, mean +- 3 sd over seeds 1-8
# (tests/extremes/spread.py: 2.226 +- 0.225; Lube et al. 2005, 1.2 a = 2.4, is inside).
expect_in_range("runout at H0/L0 = 2" "${prev}" 1.551 2.901)
