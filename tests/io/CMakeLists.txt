talus_gtest(io_unit SOURCES test_atomic.cpp LABELS unit)
