# Runout grows with the aspect ratio: the same small column at H0/L0 = 0.5 and 2.
set(prev -1)
foreach(a 0.5 2)
  execute_process(COMMAND ${TALUS} run ${DECK} --out ${OUT}_a${a} --quiet --set column/aspect_ratio=${a}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "run at H0/L0 = ${a} failed (${rc}): ${o}${e}")
  endif()
  file(READ ${OUT}_a${a}/summary.json s)
  string(REGEX MATCH "\"collapse\\.runout\": ([-+0-9.eE]+)" m "${s}")
  set(r ${CMAKE_MATCH_1})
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
