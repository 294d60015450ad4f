# Cross-backend determinism (label backend), registered only when this build is given a
# talus built on another Kokkos backend: -DTALUS_OTHER_BACKEND=/path/to/talus
# (cmake/serial_backend.sh passes the OpenMP build's talus to the Serial build).
# kernel_bits: one hash per Tpetra/Belos/Ifpack2 operation, to diff between builds when the
# states differ (not built by default: cmake --build <dir> --target kernel_bits).
add_executable(kernel_bits EXCLUDE_FROM_ALL kernel_bits.cpp)
target_link_libraries(kernel_bits PRIVATE talus_deps)

set(TALUS_OTHER_BACKEND "" CACHE FILEPATH "a talus built on another Kokkos backend (tests/backend/)")
if(NOT TALUS_OTHER_BACKEND)
  return()
endif()
message(STATUS "talus: backend tests against ${TALUS_OTHER_BACKEND}")

# talus_backend_test(NAME DECK [SETS k=v|k=v] [CLOSE k|k] [NP n])
function(talus_backend_test name deck)
  cmake_parse_arguments(T "" "SETS;CLOSE;NP" "" ${ARGN})
  string(REPLACE ";" "|" mpirun "${TALUS_MPIRUN}")  # a list does not survive -D
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> -DOTHER=${TALUS_OTHER_BACKEND} -DDECK=${deck}
                   "-DSETS=${T_SETS}" "-DCLOSE=${T_CLOSE}" -DNP=${T_NP} "-DMPIRUN=${mpirun}"
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/compare.cmake)
  set_tests_properties(${name} PROPERTIES LABELS backend ENVIRONMENT "${TALUS_TEST_ENV}")
endfunction()
set(decks ${CMAKE_SOURCE_DIR}/tests/decks_ok)

# Bit for bit: the dry column with the default coloured Gauss-Seidel and with relaxed
# Jacobi (its reductions); the immersed column with the deck's direct KLU2 solve, on 1 rank
# and on 2 (the distributed fluid, MPI reductions).
talus_backend_test(backend_dry ${decks}/tiny_column.yaml)
talus_backend_test(backend_dry_jacobi ${decks}/tiny_column.yaml SETS nscd/solver=jacobi)
talus_backend_test(backend_immersed ${decks}/tiny_immersed.yaml)
talus_backend_test(backend_immersed_np2 ${decks}/tiny_immersed.yaml NP 2)
# To round-off: Belos GMRES + Ifpack2 (the default fluid solver). KokkosKernels' Serial
# sparse product sums each row in four partial sums, the OpenMP one in order, and the Krylov
# dot products follow the thread count, so the last bits differ (docs/reliability.md).
talus_backend_test(backend_immersed_belos ${decks}/tiny_immersed.yaml SETS fluid/solver=belos
                   CLOSE collapse.runout|collapse.Hf|final.ep)
