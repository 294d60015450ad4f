# Fluid-grain coupling tests: kernels (porosity, drag law, action-reaction, determinism)
# and settling / exchange with the fluid solver.
talus_gtest(coupling_unit SOURCES test_coupling_kernels.cpp LABELS unit coupling)
talus_gtest(coupling_physics SOURCES test_coupling_settling.cpp LABELS physics coupling RANKS 1 2)
foreach(t coupling_physics_np2_t1 coupling_physics_np2_t2)
  set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endforeach()
# The coupling outputs must be the same bits on 1 and 2 threads.
add_test(NAME coupling_threads COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:coupling_unit>
         -P ${CMAKE_CURRENT_SOURCE_DIR}/threads.cmake)
set_tests_properties(coupling_threads PROPERTIES LABELS "unit;coupling" ENVIRONMENT "${TALUS_TEST_ENV}")
# The immersed tank hydrostatic away from the grains, through talus run (the deck's gravity
# reaches the fluid: buoyancy).
add_test(NAME immersed_tank_hydrostatic
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hydrostatic.py $<TARGET_FILE:talus>
                 ${CMAKE_SOURCE_DIR}/tests/extremes/immersed.yaml ${CMAKE_CURRENT_BINARY_DIR}/out/hydrostatic)
set_tests_properties(immersed_tank_hydrostatic PROPERTIES LABELS "physics;coupling" ENVIRONMENT "${TALUS_TEST_ENV}")
