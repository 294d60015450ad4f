# Python plotting tools (tools/talus_plot.py, tools/sweep_plot.py) on synthetic data.
# Needs Debian's /usr/bin/python3 with numpy, matplotlib and h5py.
add_test(NAME tools_plots COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_plots.py ${CMAKE_SOURCE_DIR}/tools)
set_tests_properties(tools_plots PROPERTIES LABELS unit)

# The module layers (docs/architecture.md): no #include in src/ or kernels/ runs back up the
# order, and the build's per-module views refuse one that would.
add_test(NAME include_graph COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/include_graph.py ${CMAKE_SOURCE_DIR})
set_tests_properties(include_graph PROPERTIES LABELS unit)
# Each view compiles a header of a layer below and refuses one of a layer above.
foreach(pair "core;io/output.hpp" "grains;kernels/fluid/p1.hpp" "sim;coupling/coupler.hpp" "scenes;app/run.hpp")
  list(GET pair 0 low)
  list(GET pair 1 high)
  add_test(NAME layer_view_${low} COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DLAYERS=${CMAKE_BINARY_DIR}/layers
           -DLOW=${low} -DOWN=core/exit_code.hpp -DHIGH=${high} -P ${CMAKE_CURRENT_SOURCE_DIR}/layer_view.cmake)
  set_tests_properties(layer_view_${low} PROPERTIES LABELS unit)
endforeach()
