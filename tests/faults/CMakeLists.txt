# Faults (label faults): SIGKILL a small dry and a small immersed run at seeded random moments, 20 times each,
# at least one of them inside a write (--min-mid-write, default 1)
# (kill_restart.py says what each kill must leave behind).
add_executable(h5_readable h5_readable.cpp)
target_link_libraries(h5_readable PRIVATE talus_lib)
add_test(NAME faults_kill_restart
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/kill_restart.py --talus $<TARGET_FILE:talus>
                 --checker $<TARGET_FILE:h5_readable> --deck ${CMAKE_SOURCE_DIR}/tests/decks_ok/tiny_column.yaml
                 --out ${CMAKE_CURRENT_BINARY_DIR}/out/kill_restart --bitwise)
set_tests_properties(faults_kill_restart PROPERTIES LABELS faults ENVIRONMENT "${TALUS_TEST_ENV}" TIMEOUT 600)
# At the deck's checkpoint interval (0: at the end only) a kill loses the run so far: the
# next start begins afresh in the same folder and must still end bit for bit, with no stale
# temporary or snapshot left.
add_test(NAME faults_kill_restart_default_checkpoints
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/kill_restart.py --talus $<TARGET_FILE:talus>
                 --checker $<TARGET_FILE:h5_readable> --deck ${CMAKE_SOURCE_DIR}/tests/decks_ok/tiny_column.yaml
                 --out ${CMAKE_CURRENT_BINARY_DIR}/out/kill_restart_default --bitwise --default-checkpoints
                 --kills 8 --min-mid-write 0)
set_tests_properties(faults_kill_restart_default_checkpoints PROPERTIES LABELS faults ENVIRONMENT "${TALUS_TEST_ENV}" TIMEOUT 600)
# The same for an immersed column, killed in its collapse (released at step 3,720): the fluid snapshots and the fluid state in the checkpoint
# survive every kill, and the resumed run ends with the uninterrupted grain and fluid hashes.
add_test(NAME faults_kill_restart_immersed
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/kill_restart.py --talus $<TARGET_FILE:talus>
                 --checker $<TARGET_FILE:h5_readable> --deck ${CMAKE_SOURCE_DIR}/tests/decks_ok/tiny_immersed.yaml
                 --out ${CMAKE_CURRENT_BINARY_DIR}/out/kill_restart_immersed --bitwise --start-step 3800)
set_tests_properties(faults_kill_restart_immersed PROPERTIES LABELS faults ENVIRONMENT "${TALUS_TEST_ENV}" TIMEOUT 900)

# A full disk: exit 1 with the reason, no result half-written (a write shim, and a tmpfs
# where mount is allowed).
# An output folder on a read-only file system or without permission (tests/faults/errno_shim.c).
add_library(errno_shim MODULE errno_shim.c)
target_link_libraries(errno_shim PRIVATE ${CMAKE_DL_LIBS})
add_test(NAME faults_readonly_out
         COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/readonly_out.sh $<TARGET_FILE:talus> $<TARGET_FILE:errno_shim>
                 ${CMAKE_SOURCE_DIR}/tests/decks_ok/tiny_column.yaml ${CMAKE_CURRENT_BINARY_DIR}/out/readonly_out)
set_tests_properties(faults_readonly_out PROPERTIES LABELS faults ENVIRONMENT "${TALUS_TEST_ENV}")
add_library(enospc_shim MODULE enospc_shim.c)
target_link_libraries(enospc_shim PRIVATE ${CMAKE_DL_LIBS})
add_test(NAME faults_full_disk
         COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/full_disk.sh $<TARGET_FILE:talus> $<TARGET_FILE:h5_readable>
                 $<TARGET_FILE:enospc_shim> ${CMAKE_SOURCE_DIR}/tests/decks_ok/tiny_column.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/out/full_disk)
set_tests_properties(faults_full_disk PROPERTIES LABELS faults ENVIRONMENT "${TALUS_TEST_ENV}")
