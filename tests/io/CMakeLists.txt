talus_gtest(io_unit SOURCES test_atomic.cpp test_state.cpp LABELS unit)
