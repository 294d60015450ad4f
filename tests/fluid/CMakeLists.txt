# Fluid solver tests (issue 5). Validation cases carry the `physics` label.
talus_gtest(test_fluid_mesh SOURCES test_fluid_mesh.cpp LABELS unit fluid)
talus_gtest(test_fluid_validation SOURCES test_fluid_validation.cpp LABELS physics fluid RANKS 1 2)
talus_gtest(test_fluid_parallel SOURCES test_fluid_parallel.cpp LABELS physics fluid RANKS 2)
