# Each scene models only what it needs (docs/scenes.md): summary.json's model.* counts
# what the builders made; a section the scene does not read is named in a warning.
function(talus_scene_model name deck)
  cmake_parse_arguments(T "" "" "SETS;CHECKS" ${ARGN})
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> -DDECK=${deck}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/${name} "-DSETS=${T_SETS}" "-DCHECKS=${T_CHECKS}"
                   -P ${CMAKE_SOURCE_DIR}/tests/check_summary.cmake)
  set_tests_properties(${name} PROPERTIES LABELS unit ENVIRONMENT "${TALUS_TEST_ENV};OMP_NUM_THREADS=1")
endfunction()
set(XD ${CMAKE_SOURCE_DIR}/tests/extremes)

# A dry column builds a grain engine and no mesh, fluid solver or coupler.
talus_scene_model(scene_dry_builds_no_fluid ${XD}/column.yaml SETS column/max_time=0.01
                  CHECKS model.grain_engines:1:1 model.meshes:0:0 model.fluid_solvers:0:0 model.couplers:0:0)
# A fluid-only case builds its mesh and solver, no grain engine and no coupler.
talus_scene_model(scene_fluid_builds_no_grains ${CMAKE_SOURCE_DIR}/inputs/fluid_rest.yaml
                  CHECKS model.grain_engines:0:0 model.meshes:1:1 model.fluid_solvers:1:1 model.couplers:0:0)
# An immersed column builds all four, once each. Its fluid timers are a part of the
# collapse's stepping time, most of it on this 20-grain column in a 157-node tank (0.95
# measured); KLU2 counts one linear iteration per Newton iteration.
talus_scene_model(scene_immersed_builds_all ${XD}/immersed.yaml SETS column/max_time=0.01
                  CHECKS model.grain_engines:1:1 model.meshes:1:1 model.fluid_solvers:1:1 model.couplers:1:1
                         fluid.wall_share:0.3:1 fluid.max_step_linear_iterations:1:10)

# Sections the scene does not read: a warning each, from `talus check` and in a run's log.
talus_deck_test(scene_unused_sections_warned ARGS check;${CMAKE_CURRENT_SOURCE_DIR}/bodies_with_unused.yaml EXPECT_RC 0
                REGEX "warning: deck [^ ]*bodies_with_unused.yaml: section 'column' is not used by a 'bodies' scene \\(ignored\\).*warning: deck [^ ]*: section 'fluid' is not used by a 'bodies' scene"
                LABELS unit)
talus_deck_test(scene_unused_section_logged
                ARGS run;${CMAKE_SOURCE_DIR}/inputs/fluid_rest.yaml;--out;@OUT@;--set;nscd/dt=1e-3 EXPECT_RC 0
                REGEX "warning: deck [^ ]*fluid_rest.yaml: section 'nscd' is not used by a 'fluid' scene" LABELS unit)

# Samples are cached by how they are made: a preset reuses the default's sample.
add_test(NAME scene_sample_cache_key
         COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> -DDECK=${XD}/column.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/scene_sample_cache_key -P ${CMAKE_CURRENT_SOURCE_DIR}/sample_cache.cmake)
set_tests_properties(scene_sample_cache_key PROPERTIES LABELS unit ENVIRONMENT "${TALUS_TEST_ENV};OMP_NUM_THREADS=1")

# A run that makes its sample ends as one that reuses it (the same released column).
add_test(NAME scene_sample_reuse
         COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> -DDECK=${CMAKE_SOURCE_DIR}/tests/decks_ok/tiny_column.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/scene_sample_reuse -P ${CMAKE_CURRENT_SOURCE_DIR}/sample_reuse.cmake)
set_tests_properties(scene_sample_reuse PROPERTIES LABELS unit ENVIRONMENT "${TALUS_TEST_ENV}")

# A sample made without the overlap projection and released with it: the column starts
# within the allowance (0.002 of the smallest diameter, 4.1e-6 m; 5.4e-6 leaves the stop
# test's tenth and the linearised gaps) and lifting the pile is not counted as energy
# injected (the reference is taken after it). Without the relief the collapse starts at the
# sample's 8.0e-6 m.
talus_scene_model(scene_release_relieves_overlap ${CMAKE_SOURCE_DIR}/tests/decks_ok/tiny_column.yaml
                  SETS nscd/overlap_projection=0.002 column/max_time=0.1
                  CHECKS release.overlap_before:6e-6:1 release.overlap_after:0:5.4e-6 overlap.max:0:5.4e-6
                         energy.Ed_min_over_Ep0:-1e-6:1)

# One fluid step per 5 grain steps (fluid/dt 1 ms, nscd/dt 2e-4 s) on the 406-grain immersed
# column: with the grains' drag refreshed at every grain step (fluid/grain_drag: refreshed,
# the default) it collapses and stops, every fluid step converged; holding the exchange's
# forces for the five steps blows up at t = 2.35 s (grain 322 at 116 m/s). The runout: the
# column collapses (one fluid step per grain step: 0.77) and less than dry (1.10).
talus_scene_model(scene_immersed_fluid_step_five ${CMAKE_SOURCE_DIR}/tests/decks_ok/wide_immersed.yaml
                  SETS fluid/dt=1e-3
                  CHECKS fluid.unconverged_steps:0:0 collapse.runout:0.4:1.05 overlap.max_over_d:0:0.02
                         energy.Ed_min_over_Ep0:-1e-3:1)
