# Python plotting tools (tools/talus_plot.py, tools/sweep_plot.py) on synthetic data.
# Needs Debian's /usr/bin/python3 with numpy, matplotlib and h5py.
add_test(NAME tools_plots COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_plots.py ${CMAKE_SOURCE_DIR}/tools)
set_tests_properties(tools_plots PROPERTIES LABELS unit)
