# `talus defaults > file` then `talus check file`: the printed schema must be a
# valid deck. cmake -DTALUS=exe -DOUT=dir -P defaults_roundtrip.cmake
cmake_minimum_required(VERSION 3.18)
if(NOT TALUS OR NOT OUT)
  message(FATAL_ERROR "defaults_roundtrip.cmake: -DTALUS and -DOUT are required")
endif()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
set(deck "${OUT}/defaults.yaml")

execute_process(COMMAND "${TALUS}" defaults RESULT_VARIABLE rc OUTPUT_VARIABLE text ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "talus defaults: exit code ${rc}, expected 0\n${text}\n${err}")
endif()
if(NOT text MATCHES "(^|\n)talus:")
  message(FATAL_ERROR "talus defaults: no 'talus:' line in its output\n${text}\n${err}")
endif()
file(WRITE "${deck}" "${text}")

execute_process(COMMAND "${TALUS}" check "${deck}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "defaults[.]yaml: ok")
  message(FATAL_ERROR "talus check ${deck}: exit code ${rc}, expected 0 and 'ok'\n"
                      "--- stdout ---\n${out}\n--- stderr ---\n${err}")
endif()
message(STATUS "talus defaults | talus check: ok (${deck})")
