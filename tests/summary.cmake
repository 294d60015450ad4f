# Helpers of the deck-level test scripts (include()d by them).

# talus_run(WHAT arg...): run talus with the arguments; fail the test naming WHAT if it fails.
function(talus_run what)
  execute_process(COMMAND ${TALUS} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}): ${o}${e}")
  endif()
endfunction()

# summary_value(DIR KEY VAR): the number or string KEY of DIR/summary.json into VAR; a
# missing (or null) value fails the test.
function(summary_value dir key var)
  file(READ ${dir}/summary.json s)
  string(REPLACE "." "\\." rkey "${key}")
  string(REGEX MATCH "\"${rkey}\": (\"[^\"]*\"|[-+0-9.eE]+)" m "${s}")
  if(NOT m)
    message(FATAL_ERROR "${dir}/summary.json has no value ${key}")
  endif()
  string(REPLACE "\"" "" v "${CMAKE_MATCH_1}")
  set(${var} "${v}" PARENT_SCOPE)
endfunction()

# set_args(SETS VAR): "key=value|key=value" (a list does not survive -D) as --set arguments.
function(set_args sets var)
  set(out "")
  if(sets)
    string(REPLACE "|" ";" kvs "${sets}")
    foreach(kv ${kvs})
      list(APPEND out --set ${kv})
    endforeach()
  endif()
  set(${var} "${out}" PARENT_SCOPE)
endfunction()

# parse_range(SPEC KEY LO HI): "key:lo:hi" into the three variables.
function(parse_range spec key lo hi)
  string(REPLACE ":" ";" p "${spec}")
  list(GET p 0 k)
  list(GET p 1 l)
  list(GET p 2 h)
  set(${key} ${k} PARENT_SCOPE)
  set(${lo} ${l} PARENT_SCOPE)
  set(${hi} ${h} PARENT_SCOPE)
endfunction()

# expect_in_range(KEY V LO HI): V must be a number in [LO, HI]. A text is not a number, and
# "v LESS lo OR v GREATER hi" would let it pass (both comparisons are false).
function(expect_in_range key v lo hi)
  if(NOT "${v}" MATCHES "^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$")
    message(FATAL_ERROR "${key} = '${v}' is not a number")
  endif()
  if(NOT (v GREATER_EQUAL lo AND v LESS_EQUAL hi))
    message(FATAL_ERROR "${key} = ${v} outside [${lo}, ${hi}]")
  endif()
  message(STATUS "${key} = ${v} in [${lo}, ${hi}]")
endfunction()

# expect_blow_up(WHAT OUT REGEX deck args...): the run stops with exit 1, a message naming the
# time, the step and the stage then REGEX, and summary status "blow-up"; the message is left
# in blow_up_message.
function(expect_blow_up what out regex)
  file(REMOVE_RECURSE ${out})
  execute_process(COMMAND ${TALUS} run ${ARGN} --out ${out} --quiet RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e
                  TIMEOUT 600)
  if(NOT rc EQUAL 1)
    message(FATAL_ERROR "${what}: expected exit 1, got ${rc}: ${o}${e}")
  endif()
  if(NOT "${o}${e}" MATCHES "numerical blow-up at t = [0-9.e-]+ s \\(step [0-9]+, stage [a-z_]+\\): ${regex}")
    message(FATAL_ERROR "${what}: the message does not name the step, the quantity and the grain: ${o}${e}")
  endif()
  set(blow_up_message "${o}${e}" PARENT_SCOPE)
  summary_value(${out} status status)
  if(NOT status STREQUAL "blow-up")
    message(FATAL_ERROR "${what}: summary status is ${status}")
  endif()
endfunction()
