# Benchmarks: programs that print figures (not tests). See perf/README.md.
add_executable(bench_grains bench_grains.cpp)
target_link_libraries(bench_grains PRIVATE talus_lib)
target_compile_options(bench_grains PRIVATE -Wall -Wextra)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fluid/CMakeLists.txt)
  add_subdirectory(fluid)
endif()
# A run's window (run/export_window_step) stepped on this build's backend.
add_executable(bench_window bench_window.cpp)
target_link_libraries(bench_window PRIVATE talus_lib)
target_compile_options(bench_window PRIVATE -Wall -Wextra)
