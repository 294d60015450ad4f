# The extremes suite (label extremes, docs/extremes.md): reduced-scale runs with one
# setting pushed to its limit. Each asserts, through extreme.cmake, finite numbers, the
# largest interpenetration from the positions below 1 % of d (or reported: how deep, when,
# where), E_d >= -1e-6 E_p(0), and the outcome the extreme should have, bounded from both
# sides where a seed spread measures it (tests/extremes/spread.py).
set(XD ${CMAKE_CURRENT_SOURCE_DIR})

# talus_extreme(NAME DECK [SETS k=v ...] [CHECKS key:lo:hi ...] [SERIES col:lo:hi ...]
#               [REF_SETS k=v ...] [LESS key ...] [LOG regex])
function(talus_extreme name deck)
  cmake_parse_arguments(T "" "LOG" "SETS;CHECKS;SERIES;REF_SETS;LESS" ${ARGN})
  set(defs -DTALUS=$<TARGET_FILE:talus> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/extremes_${name} -DDECK=${deck})
  foreach(v SETS CHECKS SERIES LESS)
    string(REPLACE ";" "|" joined "${T_${v}}")
    list(APPEND defs "-D${v}=${joined}")
  endforeach()
  if(T_REF_SETS)
    string(REPLACE ";" "|" joined "${T_REF_SETS}")
    list(APPEND defs "-DREF_SETS=${joined}")
  endif()
  list(APPEND defs "-DLOG=${T_LOG}")
  add_test(NAME extremes_${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${XD}/extreme.cmake)
  set_tests_properties(extremes_${name} PROPERTIES LABELS extremes ENVIRONMENT "${TALUS_TEST_ENV};OMP_NUM_THREADS=1")
endfunction()

# H0/L0 = 0.125: a short column keeps its height; almost no grain moves.
talus_extreme(aspect_ratio_short ${XD}/column.yaml SETS column/width=0.12 column/aspect_ratio=0.125
              CHECKS collapse.Hf_over_H0:0.9:1.1 collapse.runout:0:0.05 fabric.moving_grains:0:5)
# H0/L0 = 16: a tower one grain wide falls and runs out many L0 (the 0.4 s window ends before
# rest). Bounds: mean +- 3 sd over seeds 1-8 (spread.py): runout 11.32 +- 0.78, Hf/H0 0.171 +- 0.029.
talus_extreme(aspect_ratio_tall ${XD}/column.yaml SETS column/width=0.01 column/aspect_ratio=16 column/settle_max_time=1.0
              CHECKS collapse.runout:8.98:13.67 collapse.Hf_over_H0:0.085:0.257)
# theta0 = 0: the brick wall barely collapses (paper, section IV).
talus_extreme(brick_wall ${XD}/column.yaml SETS column/orientation=oriented column/theta0=0
              CHECKS collapse.runout:0:0.05 fabric.moving_grains:0:2 collapse.at_rest:1:1)
# mu = 0: frictionless grains spread to the far wall (runout 5 L0) and keep a quarter of H0.
talus_extreme(friction_zero ${XD}/column.yaml SETS physics/friction_grain=0 physics/friction_wall=0
              CHECKS collapse.runout:3:5.01 collapse.Hf_over_H0:0:0.5)
# mu = 10 on the wide column (400 grains; the tiny column's runout spreads over 0-1.2 L0 with
# the seed): at rest, Hf/H0 and runout in the mu = 10 band over seeds 1-8 (1.003 +- 0.021,
# 0.665 +- 0.276, spread.py), and a runout below the default friction's (mu_g 0.9, mu_w 0.3)
# on the same sample, as on all 8 seeds (by 0.10 to 0.81 L0; preparation is frictionless).
talus_extreme(friction_ten ${CMAKE_SOURCE_DIR}/tests/decks_ok/wide_column.yaml SETS physics/friction_grain=10 physics/friction_wall=10
              CHECKS collapse.at_rest:1:1 collapse.Hf_over_H0:0.940:1.067 collapse.runout:0:1.49
              REF_SETS physics/friction_grain=0.9 physics/friction_wall=0.3 LESS collapse.runout)
# A time step 10x the deck's (2e-3 s on the wide column): sub-stepping bounds each move, so
# the collapse stays inside the seed band of the 2e-4 s runs (tests/regression/wide_column.json:
# runout 1.051 +- 3 x 0.159, Hf/H0 1.003 +- 3 x 0.021). Over seeds 1-8 the 10x runs give
# 0.990 +- 0.169 and 1.002 +- 0.022.
talus_extreme(time_step_10x ${CMAKE_SOURCE_DIR}/tests/decks_ok/wide_column.yaml SETS nscd/dt=2e-3 column/preparation_dt=2e-4
              CHECKS collapse.runout:0.574:1.529 collapse.Hf_over_H0:0.938:1.067 collapse.at_rest:1:1
              SERIES substeps:2:64)
# Sleeping bodies (nscd/sleep_speed) on the wide column: at 0.01 sqrt(g d) nearly every grain
# sleeps at some time (354-401 of 400), and the collapse stays inside the default's seed band
# (as time_step_10x; over seeds 1-8 runout 1.12 +- 0.24, max 1.49, and Hf/H0 1.003 +- 0.021,
# against 1.05 +- 0.16 and the same Hf/H0). At the range's top (1 sqrt(g d), 0.2 m/s here)
# grains freeze in the flow: a shorter runout than without sleeping on the same sample (8 of
# 8 seeds, 0.45 +- 0.46), nothing else wrong.
talus_extreme(sleep_wide_column ${CMAKE_SOURCE_DIR}/tests/decks_ok/wide_column.yaml SETS nscd/sleep_speed=0.01
              CHECKS collapse.runout:0.574:1.529 collapse.Hf_over_H0:0.938:1.067 collapse.at_rest:1:1
                     nscd.slept:100:1e9 nscd.most_asleep:300:500)
talus_extreme(sleep_speed_max ${CMAKE_SOURCE_DIR}/tests/decks_ok/wide_column.yaml SETS nscd/sleep_speed=1
              CHECKS collapse.at_rest:1:1 collapse.Hf_over_H0:0.938:1.067
              REF_SETS nscd/sleep_speed=0 LESS collapse.runout)
# nscd/tol 1e-12, capped at 20 iterations: every solve stops at the cap, is split and then
# accepted and counted; the run goes on (the sample is made at 1e-6).
talus_extreme(tolerance_1e-12_capped ${XD}/column.yaml
              SETS nscd/tol=1e-12 nscd/max_iterations=20 column/preparation_tol=1e-6 column/max_time=0.03
              CHECKS nscd.max_iterations_seen:20:20 nscd.unconverged_steps:100:1e9 nscd.splits:100:1e9)
# An open far end (floor 0.5 L0): grains run off and are removed, counted, their mass and
# energy (E_p + E_k at removal, > 0 and below E_0) kept in the balance.
talus_extreme(grains_leave_domain ${XD}/column.yaml SETS column/open_end=true column/floor_length=0.015
              CHECKS removal.grains:1:57 removal.energy:1e-6:0.19 removal.mass_balance:-1e-12:1e-12
                     removal.mass:1e-3:1.27
              LOG "removed [0-9]+ grain\\(s\\) that left the domain")
# 0 grains: a floor alone finishes cleanly.
talus_extreme(zero_grains ${XD}/empty.yaml CHECKS grains:0:0 time:0.0999:0.1001 final.ek:0:0)
# 1 grain: falls from 5 cm, tips over and rests flat on the floor (E_p = m g r = 2.113e-4 J/m).
talus_extreme(one_grain ${XD}/one_grain.yaml CHECKS final.ep:2.10e-4:2.13e-4 final.ek:0:1e-12
              energy.Ed_final:9.5e-3:9.83e-3)
# An overlap no solver makes (two disks 60 % of d into each other, guard off): the run
# must report it (summary overlap.*, a warning naming the step and the contact).
talus_extreme(overlap_reported ${CMAKE_SOURCE_DIR}/tests/decks_ok/overlapping_pair.yaml SETS run/max_overlap=0
              CHECKS overlap.exceeded:1:1 overlap.max_over_d:0.59:0.61 overlap.grain_a:0:0 overlap.grain_b:1:1)

# Immersed extremes: E_d (with the fluid's kinetic energy and the buoyant weight) never
# below -1e-6 E_p(0), as for the dry ones (docs/extremes.md).
# rho_f/rho = 0.99: nearly neutrally buoyant grains (g* = g/100) spread less than in water
# in the same 0.1 s (0.003 L0 against 0.014 L0).
talus_extreme(neutrally_buoyant ${XD}/immersed.yaml SETS fluid/density=1821.6 column/max_time=0.1
              CHECKS collapse.runout:0:0.01
              REF_SETS column/max_time=0.1 LESS collapse.runout)
# Fluid elements of 1 grain length (7 mm, about d x 3) and of 10 (7 cm: one element over
# the column's height) both run; the fine mesh sees the packing's porosity down to its floor.
talus_extreme(fluid_mesh_1_grain_length ${XD}/immersed.yaml SETS fluid/mesh/h=0.007 fluid/dt=1e-3 column/max_time=0.1
              CHECKS fluid.nodes:250:400 collapse.runout:0:0.1)
talus_extreme(fluid_mesh_10_grain_lengths ${XD}/immersed.yaml SETS fluid/mesh/h=0.07 column/max_time=0.1
              CHECKS fluid.nodes:4:20 collapse.runout:0:0.1)
# Porosity driven to its floor: fluid/porosity_min = 0.3, above the packing's nodal porosity,
# so the clamp holds at several nodes (counted and logged); the run stays sound.
talus_extreme(porosity_floor ${XD}/immersed.yaml SETS fluid/porosity_min=0.3 column/max_time=0.1
              CHECKS fluid.max_clamped_nodes:1:1000 LOG "porosity clamped to fluid/porosity_min at [0-9]+ nodes")
