# Campaigns (talus study, talus sweep; docs/study.md) on a tiny study of the paper's shape:
# distribution over 2 ranks, --list through xargs, kill -9 and resume, each against the
# study run in one process (the fixture study_sequential).
string(REPLACE ";" "|" _mpirun "${TALUS_MPIRUN}")  # one argument: mpiexec|--oversubscribe|-n
set(_py /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/campaign.py $<TARGET_FILE:talus> ${_mpirun}
        ${CMAKE_CURRENT_BINARY_DIR}/out)
add_test(NAME study_sequential COMMAND ${_py} seq)
set_tests_properties(study_sequential PROPERTIES FIXTURES_SETUP study_ref)
foreach(t ranks groups list kill stale)
  add_test(NAME study_${t} COMMAND ${_py} ${t})
  set_tests_properties(study_${t} PROPERTIES FIXTURES_REQUIRED study_ref)
endforeach()
add_test(NAME study_sweep_np2 COMMAND ${_py} sweep)
foreach(t study_sequential study_ranks study_groups study_stale study_list study_kill study_sweep_np2)
  set_tests_properties(${t} PROPERTIES LABELS regression ENVIRONMENT "${TALUS_TEST_ENV}" TIMEOUT 300)
endforeach()
# Bad input to a study: exit 2 with a message naming the file and the key.
talus_deck_test(study_bad_scale DECK ${CMAKE_SOURCE_DIR}/inputs/study/paper.yaml EXPECT_RC 2
                REGEX "paper.yaml: study/scales/huge: missing" LABELS unit ARGS study @DECK@ --scale huge --list)
