talus_gtest(grains_unit SOURCES test_kernels.cpp test_deck.cpp test_nscd_options.cpp LABELS unit)
talus_gtest(grains_physics SOURCES test_physics.cpp test_fclib.cpp test_sleep.cpp LABELS physics)
# The physics tests again with each option bundle of the Gauss-Seidel solver
# (tests/grains/helpers.hpp: apply_variant); label slow: minutes each on 2 cores.
foreach(variant legacy overrelaxed active_set checked fast nesterov tail)
  foreach(threads 1 2)
    add_test(NAME grains_physics_${variant}_t${threads}
             COMMAND grains_physics --kokkos-threads=${threads} --gtest_filter=-Stack.Jacobi*:Fclib*)
    set_tests_properties(grains_physics_${variant}_t${threads} PROPERTIES LABELS "physics;slow"
                         ENVIRONMENT "${TALUS_TEST_ENV};TALUS_NSCD_VARIANT=${variant}")
  endforeach()
endforeach()

# The FCLIB export from the command line (run/export_contact_step of the stack deck): W
# against an assembly from the geometry alone, mu, and the floor carrying 10 m g.
add_test(NAME fclib_export_cli
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fclib_cli.py $<TARGET_FILE:talus>
                 ${CMAKE_SOURCE_DIR}/inputs/validation/stack.yaml ${CMAKE_CURRENT_BINARY_DIR}/out/fclib_export_cli)
set_tests_properties(fclib_export_cli PROPERTIES LABELS "physics" ENVIRONMENT "${TALUS_TEST_ENV}")
# A run's window for perf/bench_window (run/export_window_step): read back bit for bit,
# stepped the same on 1 and 2 threads, a cut one refused.
add_test(NAME window_export_cli
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/window_cli.py $<TARGET_FILE:talus> $<TARGET_FILE:bench_window>
                 ${CMAKE_SOURCE_DIR}/tests/decks_ok/tiny_column.yaml ${CMAKE_CURRENT_BINARY_DIR}/out/window_export_cli)
set_tests_properties(window_export_cli PROPERTIES LABELS "unit" ENVIRONMENT "${TALUS_TEST_ENV}")
