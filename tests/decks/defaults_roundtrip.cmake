# `talus defaults > file` then `talus check file`: the printed schema must be a
# valid deck, and stdout must carry talus' output alone (no runtime warnings).
#   cmake -DTALUS=exe -DOUT=dir [-DCLEAN_ENV=ON] [-DOVERSUBSCRIBE=ON] -P defaults_roundtrip.cmake
# CLEAN_ENV: run as a new user would, without OMP_PROC_BIND and OMP_PLACES.
# OVERSUBSCRIBE: OMP_NUM_THREADS=1 with --kokkos-threads=2 (Kokkos warns with printf).
cmake_minimum_required(VERSION 3.18)
if(NOT TALUS OR NOT OUT)
  message(FATAL_ERROR "defaults_roundtrip.cmake: -DTALUS and -DOUT are required")
endif()
if(CLEAN_ENV)
  unset(ENV{OMP_PROC_BIND})
  unset(ENV{OMP_PLACES})
endif()
set(kokkos_args)
if(OVERSUBSCRIBE)
  set(ENV{OMP_NUM_THREADS} 1)
  set(kokkos_args --kokkos-threads=2)
endif()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
set(deck "${OUT}/defaults.yaml")

execute_process(COMMAND "${TALUS}" ${kokkos_args} defaults RESULT_VARIABLE rc OUTPUT_VARIABLE text ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "talus defaults: exit code ${rc}, expected 0\n${text}\n${err}")
endif()
# The schema's own first line opens stdout: nothing printed before it.
if(NOT text MATCHES "^# talus deck schema" OR NOT text MATCHES "\ntalus:\n")
  message(FATAL_ERROR "talus defaults: stdout does not start with the schema\n"
                      "--- stdout ---\n${text}\n--- stderr ---\n${err}")
endif()
file(WRITE "${deck}" "${text}")

execute_process(COMMAND "${TALUS}" ${kokkos_args} check "${deck}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err2)
if(NOT rc EQUAL 0 OR NOT out STREQUAL "deck ${deck}: ok\n")
  message(FATAL_ERROR "talus check ${deck}: exit code ${rc}, expected 0 and the one line 'deck ...: ok'\n"
                      "--- stdout ---\n${out}\n--- stderr ---\n${err2}")
endif()
# talus chose the binding: Kokkos has nothing to warn about, even on stderr.
if(CLEAN_ENV AND NOT OVERSUBSCRIBE AND "${err}${err2}" MATCHES "OMP_PROC_BIND")
  message(FATAL_ERROR "Kokkos still warns about OMP_PROC_BIND:\n${err}${err2}")
endif()
message(STATUS "talus defaults | talus check: ok (${deck})")
