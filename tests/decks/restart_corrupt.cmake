# `talus run DECK --restart` on a corrupt checkpoint: a file that is not HDF5 exits 2,
# as does a truncated HDF5 file; each names the file and leaves the folder as it was.
#   cmake -DTALUS=exe -DDECK=deck -DOUT=dir -P restart_corrupt.cmake
cmake_minimum_required(VERSION 3.18)
file(REMOVE_RECURSE "${OUT}")
set(run "${OUT}/run")

# Resumes, and requires the exit code, the message and an untouched folder.
function(resume what rc_wanted regex)
  file(GLOB before RELATIVE "${run}" "${run}/*")
  file(SHA256 "${run}/checkpoint.h5" sum_before)
  execute_process(COMMAND "${TALUS}" run "${DECK}" --out "${run}" --quiet --restart
                  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  file(GLOB after RELATIVE "${run}" "${run}/*")
  file(SHA256 "${run}/checkpoint.h5" sum_after)
  if(NOT rc EQUAL rc_wanted OR NOT "${o}${e}" MATCHES "${regex}")
    message(FATAL_ERROR "${what}: exit code ${rc}, expected ${rc_wanted} and '${regex}'\n${o}${e}")
  endif()
  if(NOT before STREQUAL after OR NOT sum_before STREQUAL sum_after)
    message(FATAL_ERROR "${what}: the run folder changed (${before} -> ${after})")
  endif()
  message(STATUS "${what}: exit ${rc}, folder untouched")
endfunction()

# 1. Not HDF5 at all.
file(MAKE_DIRECTORY "${run}")
file(WRITE "${run}/checkpoint.h5" "this is not a checkpoint\n")
resume("text checkpoint" 2 "--restart: [^ ]*/run/checkpoint[.]h5 is not a readable HDF5 checkpoint")

# 2. A real checkpoint cut short: HDF5's signature, then nothing readable.
file(REMOVE_RECURSE "${run}")
execute_process(COMMAND "${TALUS}" run "${DECK}" --out "${run}" --quiet --set run/max_steps=1 RESULT_VARIABLE rc)
if(NOT rc EQUAL 3 OR NOT EXISTS "${run}/checkpoint.h5")
  message(FATAL_ERROR "the stopped run should exit 3 with a checkpoint (got ${rc})")
endif()
file(GLOB outputs "${run}/*")
foreach(f ${outputs})
  if(NOT f MATCHES "checkpoint[.]h5$")
    file(REMOVE_RECURSE "${f}")  # the folder holds the checkpoint alone: nothing may appear
  endif()
endforeach()
execute_process(COMMAND head -c 512 "${run}/checkpoint.h5" OUTPUT_FILE "${run}/cut.h5")
file(RENAME "${run}/cut.h5" "${run}/checkpoint.h5")
resume("truncated checkpoint" 2 "--restart: [^ ]*/run/checkpoint[.]h5 is not a readable HDF5 checkpoint")
