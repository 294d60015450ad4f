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

# 3-4. A checkpoint HDF5 reads whose content is not a state: a NaN position, a dataset of
# the wrong shape. Exit 2 naming the file and what is wrong (the NaN once ran on and was
# reported as a numerical blow-up), the checkpoint left as it was.
foreach(mode nan shape)
  file(REMOVE_RECURSE "${run}")
  execute_process(COMMAND "${TALUS}" run "${DECK}" --out "${run}" --quiet --set run/max_steps=1 RESULT_VARIABLE rc)
  execute_process(COMMAND /usr/bin/python3 -c "
import h5py, numpy as np, sys
with h5py.File(sys.argv[1], 'r+') as f:
    q = f['bodies/q'][:]
    if sys.argv[2] == 'nan':
        q[0, 1] = np.nan
        f['bodies/q'][:] = q
    else:
        del f['bodies/q']
        f['bodies/q'] = np.vstack([q, q])
" "${run}/checkpoint.h5" ${mode} RESULT_VARIABLE prc)
  if(NOT rc EQUAL 3 OR NOT prc EQUAL 0)
    message(FATAL_ERROR "${mode}: could not make the checkpoint (${rc}, ${prc})")
  endif()
  file(SHA256 "${run}/checkpoint.h5" sum_before)
  execute_process(COMMAND "${TALUS}" run "${DECK}" --out "${run}" --quiet --restart
                  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  file(SHA256 "${run}/checkpoint.h5" sum_after)
  set(want_nan "bodies/q of body 0 is not a finite number")
  set(want_shape "checkpoint: bodies/v has 1 rows where 2 were expected")
  if(NOT rc EQUAL 2 OR NOT "${o}${e}" MATCHES "^talus: --restart: [^ ]*/run/checkpoint[.]h5: ${want_${mode}} [(]a corrupt checkpoint; run without --restart to start afresh[)]\n$"
     OR NOT sum_before STREQUAL sum_after)
    message(FATAL_ERROR "${mode} checkpoint: exit ${rc}, '${o}${e}', checkpoint kept: ${sum_before} ${sum_after}")
  endif()
  message(STATUS "${mode} checkpoint: exit 2, named, kept")
endforeach()
