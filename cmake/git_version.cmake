# Writes the version header with the commit the build is made from, "-dirty" when tracked
# files differ from it; run at every build (target talus_version), the file is rewritten
# only when its text changes, so nothing recompiles unless the commit did.
#   cmake -DSRC=<source dir> -DDST=<header> -DPROJECT_VERSION=.. -DTrilinos_VERSION=.. -P git_version.cmake
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${SRC}
                OUTPUT_VARIABLE TALUS_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT TALUS_GIT_HASH)
  set(TALUS_GIT_HASH unknown)
else()
  execute_process(COMMAND git status --porcelain --untracked-files=no WORKING_DIRECTORY ${SRC}
                  OUTPUT_VARIABLE _changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(_changes)
    string(APPEND TALUS_GIT_HASH "-dirty")
  endif()
endif()
configure_file(${SRC}/src/app/version.hpp.in ${DST} @ONLY)
