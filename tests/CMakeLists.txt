# Tests run on the default backend. GoogleTest executables run with 1 and 2 threads
# (talus_gtest); the script tests run once (README.md, "Test labels").
set(TALUS_TEST_ENV "OMP_PROC_BIND=false;OMP_WAIT_POLICY=PASSIVE;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
set(TALUS_MPIRUN ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG})

# talus_gtest(NAME SOURCES a.cpp b.cpp LABELS unit physics [RANKS 1 2])
function(talus_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LABELS;RANKS" ${ARGN})
  add_executable(${name} ${T_SOURCES} ${CMAKE_SOURCE_DIR}/tests/gtest_main.cpp)
  target_link_libraries(${name} PRIVATE talus_lib GTest::gtest)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  if(NOT T_RANKS)
    set(T_RANKS 1)
  endif()
  foreach(ranks ${T_RANKS})
    foreach(threads 1 2)
      set(tname ${name}_np${ranks}_t${threads})
      if(ranks EQUAL 1)
        add_test(NAME ${tname} COMMAND ${name} --kokkos-threads=${threads})
      else()
        add_test(NAME ${tname} COMMAND ${TALUS_MPIRUN} ${ranks} $<TARGET_FILE:${name}>
                 --kokkos-threads=${threads})
      endif()
      set_tests_properties(${tname} PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "${TALUS_TEST_ENV}")
    endforeach()
  endforeach()
endfunction()

# talus_deck_test(NAME DECK path [EXPECT_RC n] [REGEX r] LABELS ... [ARGS ...])
function(talus_deck_test name)
  cmake_parse_arguments(T "WHOLE_LINE" "DECK;EXPECT_RC;REGEX" "LABELS;ARGS" ${ARGN})
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> -DDECK=${T_DECK}
           -DEXPECT_RC=${T_EXPECT_RC} -DREGEX=${T_REGEX} -DWHOLE_LINE=${T_WHOLE_LINE} "-DARGS=${T_ARGS}"
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/${name}
           -P ${CMAKE_SOURCE_DIR}/tests/run_deck.cmake)
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "${TALUS_TEST_ENV}")
endfunction()

file(GLOB TALUS_TEST_SUBDIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(sub ${TALUS_TEST_SUBDIRS})
  if(IS_DIRECTORY ${sub} AND EXISTS ${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
include(${CMAKE_CURRENT_SOURCE_DIR}/core_tests.cmake)
