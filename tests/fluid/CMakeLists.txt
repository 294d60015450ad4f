# Fluid solver tests (issue 5). Validation cases carry the `physics` label.
talus_gtest(test_fluid_mesh SOURCES test_fluid_mesh.cpp LABELS unit fluid)
talus_gtest(test_fluid_validation SOURCES test_fluid_validation.cpp LABELS physics fluid RANKS 1 2)
talus_gtest(test_fluid_cylinder SOURCES test_fluid_cylinder.cpp LABELS physics fluid RANKS 1 2)
talus_gtest(test_fluid_backflow SOURCES test_fluid_backflow.cpp LABELS physics fluid RANKS 1 2)
talus_gtest(test_fluid_cavity1000 SOURCES test_fluid_cavity1000.cpp LABELS physics fluid)
talus_gtest(test_fluid_parallel SOURCES test_fluid_parallel.cpp LABELS physics fluid RANKS 2)
talus_gtest(test_fluid_decks SOURCES test_fluid_decks.cpp LABELS unit fluid RANKS 1 2)
# Two ranks x two threads oversubscribe two cores: spinning OpenMP threads then crawl.
foreach(t test_fluid_validation_np2_t2 test_fluid_cylinder_np2_t1 test_fluid_cylinder_np2_t2 test_fluid_parallel_np2_t2 test_fluid_decks_np2_t2
          test_fluid_validation_np2_t1 test_fluid_parallel_np2_t1 test_fluid_decks_np2_t1)
  set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endforeach()
# Schafer-Turek on two ranks takes ~45 s (KLU2 gathers to rank 0): also labelled slow.
set_property(TEST test_fluid_cylinder_np2_t1 test_fluid_cylinder_np2_t2 APPEND PROPERTY LABELS slow)

# Issue 13: tanks and size fields checked when the deck is loaded (exit 2 naming the deck and
# the key). "name|deck|key=value&key=value|regex". tiny_immersed: L0 = H0 = 0.03 m, so the
# floor ends at 0.18 m and 1.2 H0 = 0.036 m; fluid_rest: the unit square, h = 0.05.
set(_graded "fluid/mesh/h_far=0.1&fluid/mesh/fine_box=[0,0,0.5,0.5]&fluid/mesh/grow_length=0.2")
foreach(case
    "tank_too_low|tiny_immersed|fluid/mesh/size=[0.18,0.035]|key 'fluid/mesh/size': the tank is too low: its top must be at least 1.2 H0 = 0.036"
    "tank_too_short|tiny_immersed|fluid/mesh/size=[0.17,0.06]|key 'fluid/mesh/size': the tank is too short: it must reach the floor's end, x = 0.18"
    "tank_origin|tiny_immersed|fluid/mesh/origin=[0.01,0]|key 'fluid/mesh/origin': the tank must start at or left of and below"
    "refine_h_above_h|fluid_rest|fluid/mesh/refine_h=0.06&fluid/mesh/refine_box=[0,0,0.5,0.5]|key 'fluid/mesh/refine_h': must not exceed fluid/mesh/h"
    "refine_box_empty|fluid_rest|fluid/mesh/refine_h=0.01|key 'fluid/mesh/refine_box': needs xmin < xmax and ymin < ymax"
    "refine_box_outside|fluid_rest|fluid/mesh/refine_h=0.01&fluid/mesh/refine_box=[2,0,3,1]|key 'fluid/mesh/refine_box': lies outside the rectangle"
    "h_far_below_h|fluid_rest|${_graded}&fluid/mesh/h_far=0.04|key 'fluid/mesh/h_far': must be at least fluid/mesh/h"
    "h_far_negative|fluid_rest|fluid/mesh/h_far=-1|key 'fluid/mesh/h_far': value -1 is out of range"
    "h_far_structured|fluid_rest|${_graded}&fluid/mesh/structured=true|key 'fluid/mesh/h_far': grades unstructured rectangles only"
    "fine_box_empty|fluid_rest|fluid/mesh/h_far=0.1&fluid/mesh/grow_length=0.2|key 'fluid/mesh/fine_box': needs xmin < xmax"
    "fine_box_outside|fluid_rest|${_graded}&fluid/mesh/fine_box=[0,1.5,1,2]|key 'fluid/mesh/fine_box': lies outside the rectangle"
    "fine_box_alone|fluid_rest|fluid/mesh/fine_box=[0,0,0.5,0.5]|key 'fluid/mesh/fine_box': has no effect without fluid/mesh/h_far"
    "grow_length_zero|fluid_rest|${_graded}&fluid/mesh/grow_length=0|key 'fluid/mesh/grow_length': must be above 0 with fluid/mesh/h_far"
    "grow_length_negative|fluid_rest|fluid/mesh/grow_length=-0.1|key 'fluid/mesh/grow_length': value -0.1 is out of range"
    "grow_length_alone|fluid_rest|fluid/mesh/grow_length=0.2|key 'fluid/mesh/grow_length': has no effect without fluid/mesh/h_far")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 deck)
  list(GET parts 2 kvs)
  list(GET parts 3 regex)
  string(REPLACE "&" ";" kvs "${kvs}")
  set(args check @DECK@)
  foreach(kv ${kvs})
    list(APPEND args --set ${kv})
  endforeach()
  if(deck STREQUAL tiny_immersed)
    set(path ${CMAKE_SOURCE_DIR}/tests/decks_ok/tiny_immersed.yaml)
  else()
    set(path ${CMAKE_SOURCE_DIR}/inputs/${deck}.yaml)
  endif()
  talus_deck_test(fluid_mesh_deck_${name} DECK ${path} EXPECT_RC 2 REGEX "deck [^ ]*${deck}[.]yaml: ${regex}"
                  LABELS unit fluid ARGS ${args})
endforeach()
# The limits themselves pass: a tank exactly as long as the floor and 1.2 H0 high, a graded
# unit square.
talus_deck_test(fluid_mesh_deck_tank_just_enough DECK ${CMAKE_SOURCE_DIR}/tests/decks_ok/tiny_immersed.yaml
                EXPECT_RC 0 WHOLE_LINE REGEX "deck [^ ]*/tiny_immersed[.]yaml: ok" LABELS unit fluid
                ARGS check @DECK@ --set fluid/mesh/size=[0.18,0.036])
string(REPLACE "&" ";--set;" _graded_args "${_graded}")
talus_deck_test(fluid_mesh_deck_graded_ok DECK ${CMAKE_SOURCE_DIR}/inputs/fluid_rest.yaml EXPECT_RC 0 WHOLE_LINE
                REGEX "deck [^ ]*/fluid_rest[.]yaml: ok"
                LABELS unit fluid ARGS check @DECK@ --set ${_graded_args})
# Issue 13: KLU2 with kept pivots (klu_refactor), its refresh guard and its restart state.
talus_gtest(test_direct_solver SOURCES test_direct_solver.cpp LABELS unit fluid)
