# Installs the build into PREFIX, runs a tiny deck with the installed talus, plots it with
# the installed script, then swaps that script for one that leaves a mark: the mark shows
# the installed copy was used, not the source tree's (which the build also knows).
#
#   cmake -DBUILD=dir -DPREFIX=dir -DDECK=file [-DLIBDIRS=a;b] -P install_plot.cmake
cmake_minimum_required(VERSION 3.18)

file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD} --prefix ${PREFIX} failed (${rc})")
endif()
set(talus ${PREFIX}/bin/talus)
set(script ${PREFIX}/share/talus/talus_plot.py)
if(NOT EXISTS ${script})
  message(FATAL_ERROR "the install has no ${script}")
endif()
# The install drops the build's run path: the libraries the build linked.
string(REPLACE ";" ":" libs "${LIBDIRS}")
set(ENV{LD_LIBRARY_PATH} "${libs}:$ENV{LD_LIBRARY_PATH}")

function(talus_run)
  execute_process(COMMAND ${talus} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "talus ${ARGN}: exit ${rc}\n${out}")
  endif()
endfunction()

set(run ${PREFIX}/run)
talus_run(run ${DECK} --out ${run} --quiet)
talus_run(plot ${run})
file(GLOB figures ${run}/figures/*.png)
if(NOT figures)
  message(FATAL_ERROR "talus plot ${run} made no figure")
endif()

file(WRITE ${script} "import pathlib, sys\npathlib.Path(sys.argv[1], 'installed_script_ran').touch()\n")
talus_run(plot ${run})
if(NOT EXISTS ${run}/installed_script_ran)
  message(FATAL_ERROR "the installed talus did not run ${script}")
endif()
message(STATUS "the installed talus plots with ${script}")
