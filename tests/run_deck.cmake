# Runs talus once and checks its exit code and output (used by talus_deck_test).
#
#   cmake -DTALUS=exe [-DDECK=file] [-DEXPECT_RC=n] [-DREGEX=r] [-DARGS=a;b;...]
#         [-DOUT=dir] [-DABSENT=path] [-DSTDOUT_TO=file] -P run_deck.cmake
#
# ARGS is a ;-list of arguments (default: check @DECK@). In ARGS, ABSENT and
# STDOUT_TO the placeholders @DECK@ and @OUT@ stand for DECK and OUT.
# EXPECT_RC: the exit code wanted (default 0).
# REGEX: must match the output (stdout and stderr together); with -DWHOLE_LINE=ON it must
# match a whole line.
# ABSENT: a path the run must not create (it is removed before the run).
# STDOUT_TO: a file that receives stdout alone.
cmake_minimum_required(VERSION 3.18)

if(NOT DEFINED TALUS OR "${TALUS}" STREQUAL "")
  message(FATAL_ERROR "run_deck.cmake: -DTALUS=<talus executable> is required")
endif()
if(NOT DEFINED EXPECT_RC OR "${EXPECT_RC}" STREQUAL "")
  set(EXPECT_RC 0)
endif()

function(_talus_subst out text)
  string(REPLACE "@DECK@" "${DECK}" text "${text}")
  string(REPLACE "@OUT@" "${OUT}" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# Arguments, one by one so that an argument with spaces stays whole.
set(_args)
if(DEFINED ARGS AND NOT "${ARGS}" STREQUAL "")
  foreach(a IN LISTS ARGS)
    _talus_subst(a "${a}")
    list(APPEND _args "${a}")
  endforeach()
else()
  if(NOT DEFINED DECK OR "${DECK}" STREQUAL "")
    message(FATAL_ERROR "run_deck.cmake: neither ARGS nor DECK given")
  endif()
  set(_args check "${DECK}")
endif()

if(DEFINED ABSENT AND NOT "${ABSENT}" STREQUAL "")
  _talus_subst(ABSENT "${ABSENT}")
  file(REMOVE_RECURSE "${ABSENT}")
endif()

execute_process(COMMAND "${TALUS}" ${_args}
                RESULT_VARIABLE rc
                OUTPUT_VARIABLE out_text
                ERROR_VARIABLE err_text)

string(REPLACE ";" " " _shown "${_args}")
set(_report "command: ${TALUS} ${_shown}\nexit code: ${rc}\n--- stdout ---\n${out_text}\n--- stderr ---\n${err_text}\n")

if(DEFINED STDOUT_TO AND NOT "${STDOUT_TO}" STREQUAL "")
  _talus_subst(STDOUT_TO "${STDOUT_TO}")
  get_filename_component(_dir "${STDOUT_TO}" DIRECTORY)
  if(_dir)
    file(MAKE_DIRECTORY "${_dir}")
  endif()
  file(WRITE "${STDOUT_TO}" "${out_text}")
endif()

set(_fail "")
# rc is a number, or a text such as "Child aborted" when talus crashed.
if(NOT rc MATCHES "^-?[0-9]+$")
  set(_fail "${_fail}talus did not exit normally (${rc}); expected exit code ${EXPECT_RC}\n")
elseif(NOT rc EQUAL EXPECT_RC)
  set(_fail "${_fail}exit code ${rc}, expected ${EXPECT_RC}\n")
endif()
if(DEFINED REGEX AND NOT "${REGEX}" STREQUAL "")
  set(_re "${REGEX}")
  if(WHOLE_LINE)
    set(_re "(^|\n)${REGEX}\n")
  endif()
  if(NOT "${out_text}${err_text}\n" MATCHES "${_re}")
    set(_fail "${_fail}output does not match the regular expression: ${_re}\n")
  endif()
endif()
if(DEFINED ABSENT AND NOT "${ABSENT}" STREQUAL "" AND EXISTS "${ABSENT}")
  set(_fail "${_fail}${ABSENT} exists after the run; it should not have been created\n")
endif()

# The report goes out verbatim (FATAL_ERROR would re-wrap the lines).
message("${_report}")
if(_fail)
  message(FATAL_ERROR "${_fail}")
endif()
