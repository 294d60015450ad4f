# Fluid solver tests (issue 5). Validation cases carry the `physics` label.
talus_gtest(test_fluid_mesh SOURCES test_fluid_mesh.cpp LABELS unit fluid)
talus_gtest(test_fluid_validation SOURCES test_fluid_validation.cpp LABELS physics fluid RANKS 1 2)
talus_gtest(test_fluid_cylinder SOURCES test_fluid_cylinder.cpp LABELS physics fluid RANKS 1 2)
talus_gtest(test_fluid_cavity1000 SOURCES test_fluid_cavity1000.cpp LABELS physics fluid)
talus_gtest(test_fluid_parallel SOURCES test_fluid_parallel.cpp LABELS physics fluid RANKS 2)
talus_gtest(test_fluid_decks SOURCES test_fluid_decks.cpp LABELS unit fluid RANKS 1 2)
# Two ranks x two threads oversubscribe two cores: spinning OpenMP threads then crawl.
foreach(t test_fluid_validation_np2_t2 test_fluid_cylinder_np2_t1 test_fluid_cylinder_np2_t2 test_fluid_parallel_np2_t2 test_fluid_decks_np2_t2
          test_fluid_validation_np2_t1 test_fluid_parallel_np2_t1 test_fluid_decks_np2_t1)
  set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endforeach()
# Schafer-Turek on two ranks takes ~45 s (KLU2 gathers to rank 0): also labelled slow.
set_property(TEST test_fluid_cylinder_np2_t1 test_fluid_cylinder_np2_t2 APPEND PROPERTY LABELS slow)
