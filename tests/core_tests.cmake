# Deck-level tests of the dry engine and the column (run through the talus CLI).

# Every deck in inputs/ passes `talus check`.
file(GLOB_RECURSE TALUS_INPUT_DECKS ${CMAKE_SOURCE_DIR}/inputs/*.yaml)
list(FILTER TALUS_INPUT_DECKS EXCLUDE REGEX "/inputs/study/")  # study descriptions, not decks (tests/study)
foreach(deck ${TALUS_INPUT_DECKS})
  file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR}/inputs ${deck})
  string(REGEX REPLACE "[/.]" "_" tname ${rel})
  talus_deck_test(check_${tname} DECK ${deck} EXPECT_RC 0 REGEX "ok" LABELS unit)
endforeach()

# Validation decks run to completion (label physics): each asserts its own numbers
# through tests/check_summary.cmake.
function(talus_deck_run name deck)
  cmake_parse_arguments(T "" "" "CHECKS;LABELS;SETS" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/out/${name})
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> -DDECK=${deck} -DOUT=${out}
                   "-DSETS=${T_SETS}" "-DCHECKS=${T_CHECKS}" -P ${CMAKE_SOURCE_DIR}/tests/check_summary.cmake)
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "${TALUS_TEST_ENV}")
endfunction()

# A test script of tests/ run by cmake -P with TALUS, OUT (out/<name>) and the -D
# definitions given (DEFS: "VAR=value" ...).
function(talus_script_test name script)
  cmake_parse_arguments(T "" "" "DEFS;LABELS" ${ARGN})
  set(defs -DTALUS=$<TARGET_FILE:talus> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/${name})
  foreach(d ${T_DEFS})
    list(APPEND defs "-D${d}")
  endforeach()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_SOURCE_DIR}/tests/${script})
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "${TALUS_TEST_ENV}")
endfunction()
set(TALUS_DECKS_OK ${CMAKE_SOURCE_DIR}/tests/decks_ok)

# Determinism: the same column with 1 and 2 threads ends in the same state, bit for bit.
talus_script_test(determinism_threads determinism.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_column.yaml
                  LABELS physics regression)

# ... and with each option of the Gauss-Seidel solver on top of the defaults (the
# defaults: alternating order, fused launches, checks every 5, incremental colours, splits):
# the solver before them (legacy), over-relaxation, the active set, tight caps.
talus_script_test(determinism_threads_overrelaxed determinism.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_column.yaml
                  "SETS=nscd/omega=1.4|nscd/max_iterations=200" LABELS physics regression)
talus_script_test(determinism_threads_projection determinism.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_column.yaml
                  "SETS=nscd/overlap_projection=0.002" LABELS physics regression)
talus_script_test(determinism_threads_active_set determinism.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_column.yaml
                  "SETS=nscd/active_set=true|nscd/max_iterations=200" LABELS physics regression)
talus_script_test(determinism_threads_checked determinism.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_column.yaml
                  "SETS=nscd/check_every=2|nscd/stagnation_exit=true|nscd/max_splits=2|nscd/max_iterations=12"
                  LABELS physics regression)
talus_script_test(determinism_threads_plateau determinism.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_column.yaml
                  "SETS=nscd/plateau_window=10|nscd/max_iterations=300" LABELS physics regression)
talus_script_test(determinism_threads_nesterov determinism.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_column.yaml
                  "SETS=nscd/acceleration=nesterov|nscd/max_iterations=200" LABELS physics regression)
talus_script_test(determinism_threads_tail determinism.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_column.yaml
                  "SETS=nscd/tail_after=2|nscd/max_iterations=200" LABELS physics regression)
talus_script_test(determinism_threads_legacy determinism.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_column.yaml
                  "SETS=nscd/fused_sweep=false|nscd/check_every=1|nscd/alternate_order=false|nscd/incremental_colours=false|nscd/max_splits=0|nscd/stagnation_exit=false"
                  LABELS physics regression)

# Restart: interrupted (max_wall_time) then resumed equals one uninterrupted run.
# Extra stops in the frozen (steps 1380-2660 of this deck) and the free (2660-3540)
# settling stages: a restart at 1420 once lost the warm start (re-freezing cleared it).
talus_script_test(restart_equals_uninterrupted restart.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_column.yaml
                  "EXTRA_STOPS=1420|1500|2000|3000" LABELS regression)

# ... with the history-dependent options too: incremental colours (checkpointed), the
# active set, alternating order, checks every k iterations and splits.
# The blow-up guard: speed, overlap and non-finite state stop the run (exit 1) naming the
# step and the grain; the last good checkpoint restarts.
talus_script_test(blow_up_guard blow_up.cmake DEFS FREE_FALL=${CMAKE_SOURCE_DIR}/inputs/validation/free_fall.yaml
                  OVERLAPPING_PAIR=${TALUS_DECKS_OK}/overlapping_pair.yaml LABELS unit)

talus_script_test(blow_up_energy blow_up_energy.cmake DEFS DECK=${TALUS_DECKS_OK}/wide_immersed.yaml LABELS physics)

talus_script_test(restart_equals_uninterrupted_options restart.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_column.yaml
                  "SETS=nscd/incremental_colours=true|nscd/active_set=true|nscd/alternate_order=true|nscd/check_every=3|nscd/max_splits=2|nscd/max_iterations=60"
                  LABELS regression)
talus_script_test(determinism_threads_incremental determinism.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_column.yaml
                  "SETS=nscd/incremental_colours=true|nscd/active_set=true|nscd/max_iterations=200" LABELS physics regression)
# Swept by bands (nscd/band_height, 2 mm: a grain's width): the groups depend on the
# positions, not on the threads.
talus_script_test(determinism_threads_bands determinism.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_column.yaml
                  "SETS=nscd/band_height=0.002" LABELS physics regression)
talus_script_test(restart_equals_uninterrupted_bands restart.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_column.yaml
                  "SETS=nscd/band_height=0.002" LABELS regression)

# Sleeping bodies (nscd/sleep_speed): the sleep and wake decisions, the held contacts and
# the re-solves after a wake are per body and in key order, and all travel in the
# checkpoint (the flags' rest counters, held_key/held_force; the late stop, at 90 % of the
# steps, falls in the deposit, where most bodies sleep). On the tiny column about 290
# bodies fall asleep, 240 wake and 160 sub-steps are solved again.
talus_script_test(determinism_threads_sleep determinism.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_column.yaml
                  "SETS=nscd/sleep_speed=0.01" LABELS physics regression)
talus_script_test(restart_equals_uninterrupted_sleep restart.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_column.yaml
                  "SETS=nscd/sleep_speed=0.01" LABELS regression)

# Runout grows with H0/L0 (two tiny columns).
talus_script_test(runout_grows_with_aspect_ratio runout_trend.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_column.yaml
                  LABELS physics)

# Sample porosity within the paper's ranges (section II): 0.237 +/- 0.014 for random
# orientations, 0.207 +/- 0.017 for oriented columns (sample stages only).
talus_deck_run(sample_porosity_random ${TALUS_DECKS_OK}/wide_column.yaml
               SETS column/max_time=0.001 CHECKS sample.porosity:0.223:0.251 LABELS physics)
talus_deck_run(sample_porosity_oriented ${TALUS_DECKS_OK}/wide_column.yaml
               SETS column/max_time=0.001 column/orientation=oriented column/theta0=0
               CHECKS sample.porosity:0.190:0.224 LABELS physics)
# The same with the damped preparation of the tall paper-scale decks (column/preparation_damping
# 10/s): the sample stays in the paper's band.
talus_deck_run(sample_porosity_random_damped ${TALUS_DECKS_OK}/wide_column.yaml
               SETS column/max_time=0.001 column/preparation_damping=10
               CHECKS sample.porosity:0.223:0.251 LABELS physics)

# The sample made in layers (column/layer_height, 4 layers of 2 cm): seeds 1-3 keep the
# porosity and order of the sample made at once within its seed spread, and the released
# column holds no grain still fixed. With no settled layer left free under a new one
# (column/layers_free=0) the porosity is 0.243 against 0.231 +/- 0.0066: the test fails.
add_test(NAME sample_layers_keep_statistics
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/prep_layers.py $<TARGET_FILE:talus>
                 ${TALUS_DECKS_OK}/wide_column.yaml ${CMAKE_CURRENT_BINARY_DIR}/out/sample_layers 0.02)
set_tests_properties(sample_layers_keep_statistics PROPERTIES LABELS "physics" ENVIRONMENT "${TALUS_TEST_ENV}")
# A 1.2 m column made in 20 layers (column/layer_carry: all) is released at rest: the median
# E_k/(M g d) of the whole column's last 0.1 s below 1e-2 (seeds 1-3: 2e-4 to 1.8e-3) and the
# largest overlap measured from sample.h5's positions below 0.04 d (0.013-0.016 d). Its lower
# layers never held the weight of the ones above: freed from zero impulses and solved to
# nscd/tol (as before) it rings at 0.092 and overlaps 0.050 d; with the forces carried but
# to nscd/tol 0.017, to layer_final_tol but not carried 0.020: each fails.
add_test(NAME sample_layers_release_at_rest
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/prep_layers_release.py $<TARGET_FILE:talus>
                 ${TALUS_DECKS_OK}/tall_layered_column.yaml ${CMAKE_CURRENT_BINARY_DIR}/out/sample_layers_release 1e-2 0.04)
set_tests_properties(sample_layers_release_at_rest PROPERTIES LABELS "physics" ENVIRONMENT "${TALUS_TEST_ENV}")
# Layered, the tiny column is made in 3 layers; with no free layer under a new one the first
# is parked out of the engine under the fixed second while the third is made: a run stopped
# in the first layer, in the third's deposit and frozen settling (steps 6500, 7500, from
# layers_parked.h5) and in the whole column's settling (9000) resumes bit for bit; and 1 and
# 2 threads agree.
talus_script_test(restart_equals_uninterrupted_layers restart.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_column.yaml
                  "SETS=column/layer_height=0.01|column/layers_free=0" "EXTRA_STOPS=6500|7500|9000" LABELS regression)
talus_script_test(determinism_threads_layers determinism.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_column.yaml
                  "SETS=column/layer_height=0.01" LABELS physics regression)
# ... and with every layer's rebuild started from the carried forces (column/layer_carry; the
# top layer left free, so a rebuild has live contacts to carry): stopped in the second
# layer's frozen settling, in the third's deposit (the first layer's forces from
# layers_contacts.h5) and in the whole column's settling.
talus_script_test(restart_equals_uninterrupted_layers_carry restart.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_column.yaml
                  "SETS=column/layer_height=0.01|column/layer_carry=all" "EXTRA_STOPS=5000|7000|9400"
                  LABELS regression)
talus_script_test(determinism_threads_layers_carry determinism.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_column.yaml
                  "SETS=column/layer_height=0.01|column/layer_carry=all" LABELS physics regression)

# The theta0 = 0 brick-wall column barely collapses; the random one does.
talus_script_test(brick_wall_barely_collapses brick_wall.cmake DEFS DECK=${TALUS_DECKS_OK}/wide_column.yaml
                  LABELS physics)

# The dry collapse against Lube et al. 2005 (runout) and H_f/H_0 = 1 (short columns), two-
# sided from the reduced study's seed spread (tests/regression/collapse_laws.py).
add_test(NAME collapse_laws_reduced
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/regression/collapse_laws.py $<TARGET_FILE:talus>
                 ${CMAKE_SOURCE_DIR}/inputs/study/paper.yaml ${CMAKE_CURRENT_BINARY_DIR}/out/collapse_laws_reduced)
set_tests_properties(collapse_laws_reduced PROPERTIES LABELS "physics;regression" ENVIRONMENT "${TALUS_TEST_ENV}" TIMEOUT 1200)
# The tall-column exponent against Lube et al. 2005's 2D a^(2/3) branch, over the reduced
# study's dry a = 4, 8, 16 (three seeds each): about 2 h of a core, so label slow.
add_test(NAME collapse_laws_tall
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/regression/collapse_laws.py $<TARGET_FILE:talus>
                 ${CMAKE_SOURCE_DIR}/inputs/study/paper.yaml ${CMAKE_CURRENT_BINARY_DIR}/out/collapse_laws_tall tall)
set_tests_properties(collapse_laws_tall PROPERTIES LABELS "physics;slow" ENVIRONMENT "${TALUS_TEST_ENV}" TIMEOUT 14400)

# Regression against seed-spread references (tests/regression/*.json: mean +- 3 sd over seeds
# 1-8, made only by tests/regression/make_reference.py, reviewed in the diff). The tiny column
# jams on 3 of 8 seeds, so its runout band is wide: the 400-grain column carries the runout.
foreach(col tiny wide)
  add_test(NAME regression_${col}_column
           COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/regression.py --talus $<TARGET_FILE:talus>
                   --deck ${TALUS_DECKS_OK}/${col}_column.yaml
                   --reference ${CMAKE_SOURCE_DIR}/tests/regression/${col}_column.json
                   --out ${CMAKE_CURRENT_BINARY_DIR}/out/regression_${col})
  set_tests_properties(regression_${col}_column PROPERTIES LABELS "regression;physics" ENVIRONMENT "${TALUS_TEST_ENV}")
endforeach()

# The deck reference in docs/ is the schema's own output.
talus_script_test(decks_doc_up_to_date decks_doc.cmake DEFS DOC=${CMAKE_SOURCE_DIR}/docs/decks.md LABELS unit)

# The same sample released dry and in water: the immersed column runs out less.
talus_script_test(immersed_runout_below_dry immersed_vs_dry.cmake
                  DEFS DECK_dry=${TALUS_DECKS_OK}/wide_column.yaml DECK_immersed=${TALUS_DECKS_OK}/wide_immersed.yaml
                  LABELS physics coupling)

# The released column is at rest in water: the sample's impulses scaled to the buoyant
# weight (g*/g) at the release. Warm-started with its dry impulses, the pile rose in the
# first 6 ms (E_d -2.1e-4 E_p(0)); measured -1.3e-5 (the dry twin at this step: -4.7e-5,
# the gate's release). Every step is a series row, so the first ones are seen.
talus_deck_run(immersed_release_at_rest ${TALUS_DECKS_OK}/wide_immersed.yaml
               SETS column/max_time=0.02 run/series_every=1
               CHECKS energy.Ed_min_over_Ep0:-5e-5:0 LABELS physics coupling)

# The coupled loop is deterministic too: the tiny column in water on 1 and 2 threads.
talus_script_test(determinism_threads_immersed determinism.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_immersed.yaml
                  LABELS physics regression coupling)

# The immersed column on 2 ranks (distributed fluid) ends as on 1.
string(REPLACE ";" "|" talus_mpirun_arg "${TALUS_MPIRUN}")  # a list does not survive -D
talus_script_test(immersed_same_on_two_ranks immersed_ranks.cmake
                  DEFS "MPIRUN=${talus_mpirun_arg}" DECK=${TALUS_DECKS_OK}/tiny_immersed.yaml LABELS physics coupling mpi)

# Restart of an immersed collapse: the fluid state goes into the checkpoint, so the run
# stopped in the sample stages and twice in the collapse then resumed ends with the same
# grain and fluid hashes and series.csv; a checkpoint without it is refused (exit 2).
add_executable(h5_edit ${CMAKE_SOURCE_DIR}/tests/h5_edit.cpp)
target_include_directories(h5_edit SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(h5_edit PRIVATE ${HDF5_C_LIBRARIES} MPI::MPI_CXX)
talus_script_test(restart_immersed restart.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_immersed.yaml FLUID=1
                  H5EDIT=$<TARGET_FILE:h5_edit> LABELS regression coupling)
# ... and stopped by SIGTERM and by SIGINT at an arbitrary step of its collapse (sent once
# the progress shows the collapse): exit 3 with a checkpoint, then bit for bit (hashes and
# series.csv). With SIGINT left unhandled the run dies (exit -2) and the test fails.
add_test(NAME restart_immersed_signals
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/signal_restart.py $<TARGET_FILE:talus>
                 ${TALUS_DECKS_OK}/tiny_immersed.yaml ${CMAKE_CURRENT_BINARY_DIR}/out/restart_immersed_signals)
set_tests_properties(restart_immersed_signals PROPERTIES LABELS "regression;coupling" ENVIRONMENT "${TALUS_TEST_ENV}")
# ... with one fluid step per 2 grain steps: the stop one step after the late one falls
# between two fluid steps, which resume in phase (counted from the checkpointed release step).
talus_script_test(restart_immersed_two_grain_steps restart.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_immersed.yaml
                  FLUID=1 SETS=fluid/dt=4e-4 LABELS regression coupling)
# ... and with the pore response refreshed (fluid/grain_pressure): its coefficients k / phi^2
# are held between the two fluid steps too (fluid/held_kr).
talus_script_test(restart_immersed_pore_response restart.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_immersed.yaml
                  FLUID=1 "SETS=fluid/dt=4e-4|fluid/grain_pressure=refreshed" LABELS regression coupling)
# ... with Belos preconditioned by a KLU2 factorisation kept for 7 set-ups: the stops fall
# inside a window, so the resumed run must rebuild the preconditioner from the checkpointed
# values it was made from (fluid/pivot_values), not from the matrix at the restart.
talus_script_test(restart_immersed_lagged_lu restart.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_immersed.yaml FLUID=1
                  "SETS=fluid/solver=belos|fluid/preconditioner=KLU2|fluid/direct/lag=7" LABELS regression coupling)
# ... and on 2 ranks (the preconditioner factored on rank 0, applied by all).
talus_script_test(restart_immersed_lagged_lu_two_ranks restart.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_immersed.yaml FLUID=1
                  "SETS=fluid/solver=belos|fluid/preconditioner=KLU2|fluid/direct/lag=7"
                  "MPIRUN=${talus_mpirun_arg}" NP=2 LABELS regression coupling mpi)
# ... on 2 ranks (the fluid distributed: gathered to rank 0 for the checkpoint, each rank
# takes its slice back by node id).
talus_script_test(restart_immersed_two_ranks restart.cmake DEFS DECK=${TALUS_DECKS_OK}/tiny_immersed.yaml FLUID=1
                  "MPIRUN=${talus_mpirun_arg}" NP=2 LABELS regression coupling mpi)
# A settling stage stopped by column/settle_max_time while the packing still moves (here the
# deposit, cut 0.1 s after the lattice was released) warns that the sample is not at rest.
talus_deck_test(sample_stage_not_at_rest_warns DECK ${TALUS_DECKS_OK}/tiny_column.yaml EXPECT_RC 0
                REGEX "warning: deposit reached column/settle_max_time [(]0.1 s[)] still moving: E_k/[(]M g d[)] = [0-9.e+-]+ [(]at rest below column/settle_ke"
                LABELS regression ARGS run @DECK@ --out @OUT@ --set column/settle_max_time=0.1 --set column/max_time=0.01
                --set column/reuse_sample=false --set run/snapshot_every=0)
