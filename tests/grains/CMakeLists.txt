talus_gtest(grains_unit SOURCES test_kernels.cpp test_deck.cpp LABELS unit)
talus_gtest(grains_physics SOURCES test_physics.cpp test_fclib.cpp LABELS physics)
