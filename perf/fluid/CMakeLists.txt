# Fluid benchmarks (issue 5): assembly throughput and Belos/Ifpack2 solves vs node count.
add_executable(fluid_bench fluid_bench.cpp)
target_link_libraries(fluid_bench PRIVATE talus_lib)
target_compile_options(fluid_bench PRIVATE -Wall -Wextra)
