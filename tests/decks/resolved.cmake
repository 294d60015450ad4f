# `talus check DECK --print --set ...` writes the deck as it would run; each of LINES
# ("|"-separated regexes) must match one whole line of it. Catches a --set that is
# accepted but lost, or lands under another key (the indentation pins the section).
include(${CMAKE_CURRENT_LIST_DIR}/../summary.cmake)
set_args("${SETS}" args)
execute_process(COMMAND ${TALUS} check ${DECK} --print ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check --print failed (${rc}): ${e}")
endif()
string(REPLACE "|" ";" lines "${LINES}")
foreach(l ${lines})
  if(NOT "\n${o}" MATCHES "\n${l}\n")
    message(FATAL_ERROR "the resolved deck has no line matching '${l}':\n${o}")
  endif()
  message(STATUS "resolved deck has '${l}'")
endforeach()
