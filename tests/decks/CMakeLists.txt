# Deck validation and command-line tests (label unit), all named deck_*.
#
# Every bad/*.yaml deck has exactly one fault and a line
#   # expect: <regex>
# which, after "deck <path>/bad/<name>.yaml: ", must match what `talus check`
# prints; `talus check` must exit with code 2. Adding a bad deck is adding a file
# (re-run cmake). No semicolons in an expect line (it is a CMake list otherwise):
# write '.' for the ';' of "unknown key; did you mean".

set(TALUS_DECKS_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# deck_cli_test(NAME [DECK d] [EXPECT_RC n] [REGEX r] [ABSENT path] [STDOUT_TO file] [ARGS ...])
# Like talus_deck_test (tests/CMakeLists.txt) with the extra options of
# tests/run_deck.cmake. @DECK@ and @OUT@ in ARGS/ABSENT/STDOUT_TO are replaced
# by the deck and by this test's scratch folder.
function(deck_cli_test name)
  cmake_parse_arguments(T "" "DECK;EXPECT_RC;REGEX;ABSENT;STDOUT_TO" "ARGS" ${ARGN})
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> "-DDECK=${T_DECK}"
                   "-DEXPECT_RC=${T_EXPECT_RC}" "-DREGEX=${T_REGEX}" "-DARGS=${T_ARGS}"
                   "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/${name}" "-DABSENT=${T_ABSENT}"
                   "-DSTDOUT_TO=${T_STDOUT_TO}" -P ${CMAKE_SOURCE_DIR}/tests/run_deck.cmake)
  set_tests_properties(${name} PROPERTIES LABELS unit ENVIRONMENT "${TALUS_TEST_ENV}")
endfunction()

# 1. Every bad deck: `talus check` exits 2 and names the file and the key.
file(GLOB TALUS_BAD_DECKS CONFIGURE_DEPENDS ${TALUS_DECKS_DIR}/bad/*.yaml)
list(SORT TALUS_BAD_DECKS)
foreach(deck IN LISTS TALUS_BAD_DECKS)
  get_filename_component(name ${deck} NAME_WE)
  file(STRINGS ${deck} expect REGEX "^# expect: " LIMIT_COUNT 1)
  if(NOT expect)
    message(FATAL_ERROR "tests/decks: ${deck} has no '# expect: <regex>' line")
  endif()
  string(REGEX REPLACE "^# expect: *" "" expect "${expect}")
  string(STRIP "${expect}" expect)
  talus_deck_test(deck_bad_${name} DECK ${deck} EXPECT_RC 2 WHOLE_LINE
                  REGEX "talus: deck [^ ]*/bad/${name}[.]yaml: ${expect}" LABELS unit)
endforeach()

# 1b. Bytes that cannot carry an expect line (raw/): `talus check` exits 2 and names the
# file and the line.
macro(deck_raw_test name regex)
  talus_deck_test(deck_raw_${name} DECK ${TALUS_DECKS_DIR}/raw/${name}.yaml EXPECT_RC 2 WHOLE_LINE
                  REGEX "talus: deck [^ ]*/raw/${name}[.]yaml: ${regex}" LABELS unit)
endmacro()
deck_raw_test(empty "no 'talus:' section .the file is empty.")
deck_raw_test(blank "no 'talus:' section .the file is blank or comments only.")
deck_raw_test(nul_byte "line 4: column 12: a NUL byte: binary data, not a text deck")
deck_raw_test(binary "line 1: column 1: control character 0x7f: binary data, not a text deck")
deck_raw_test(invalid_utf8 "line 4: column 15: invalid UTF-8 .byte 0xe9.: a deck is ASCII text")
deck_raw_test(non_ascii "line 4: column 15: a non-ASCII character: a deck is ASCII text")
deck_raw_test(lone_cr "line 1: a lone carriage return [(]old Mac line ends[)]: end lines with LF or CRLF")
deck_raw_test(utf16 "line 1: UTF-16 text [(]a byte-order mark[)]: save the deck as ASCII [(]or UTF-8[)] text")
# Files that are not decks: a FIFO, /dev/zero, a directory, an unreadable file, 5 MB, a 1 MB
# line. Exit 2 and the reason, within a time bound (a FIFO or /dev/zero once hung). And
# paths with spaces run.
# A non-C locale (decimal comma): the same deck, the same state, C-formatted outputs.
add_test(NAME deck_locale_de
         COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/locale.sh $<TARGET_FILE:talus> ${TALUS_DECKS_DIR}/good/tiny_run.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/out/locale_de)
set_tests_properties(deck_locale_de PROPERTIES LABELS unit ENVIRONMENT "${TALUS_TEST_ENV}" TIMEOUT 300)
add_test(NAME deck_special_files
         COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/special_files.sh $<TARGET_FILE:talus> ${CMAKE_CURRENT_BINARY_DIR}/out/special_files
                 ${TALUS_DECKS_DIR}/good/tiny_run.yaml $<TARGET_FILE:errno_shim>)
set_tests_properties(deck_special_files PROPERTIES LABELS unit ENVIRONMENT "${TALUS_TEST_ENV}" TIMEOUT 120)

# 2. Good decks pass (bom_crlf: minimal.yaml with a byte-order mark and CRLF line ends).
foreach(name minimal bodies tiny_run bom_crlf)
  talus_deck_test(deck_good_${name} DECK ${TALUS_DECKS_DIR}/good/${name}.yaml EXPECT_RC 0
                  REGEX "deck [^ ]*/good/${name}[.]yaml: ok" LABELS unit)
endforeach()

# 3. `talus run` validates before it creates the output folder.
deck_cli_test(deck_run_bad_deck_writes_nothing DECK ${TALUS_DECKS_DIR}/bad/negative_dt.yaml
              EXPECT_RC 2 REGEX "key 'nscd/dt': value -0.0001 is out of range"
              ABSENT @OUT@/run ARGS run @DECK@ --out @OUT@/run)
deck_cli_test(deck_run_bad_set_writes_nothing DECK ${TALUS_DECKS_DIR}/good/minimal.yaml
              EXPECT_RC 2 REGEX "key 'nscd/tolerance': unknown key"
              ABSENT @OUT@/run ARGS run @DECK@ --out @OUT@/run --set nscd/tolerance=1e-6)

deck_cli_test(deck_run_binary_writes_nothing DECK ${TALUS_DECKS_DIR}/raw/nul_byte.yaml
              EXPECT_RC 2 REGEX "line 4: column 12: a NUL byte" ABSENT @OUT@/run ARGS run @DECK@ --out @OUT@/run)
deck_cli_test(deck_run_duplicate_writes_nothing DECK ${TALUS_DECKS_DIR}/bad/duplicate_nested_key.yaml
              EXPECT_RC 2 REGEX "key 'scene/bodies/ball/radius' is given twice" ABSENT @OUT@/run
              ARGS run @DECK@ --out @OUT@/run)
# An output folder that cannot be made (its parent is a file): exit 1 with the reason.
deck_cli_test(deck_run_unwritable_out DECK ${TALUS_DECKS_DIR}/good/tiny_run.yaml EXPECT_RC 1
              REGEX "talus: error: .*Not a directory.*tiny_run[.]yaml/run" ARGS run @DECK@ --out @DECK@/run)
# --restart without a checkpoint, or with one HDF5 cannot read: exit 2, nothing written.
deck_cli_test(deck_restart_missing DECK ${TALUS_DECKS_DIR}/good/tiny_run.yaml EXPECT_RC 2
              REGEX "--restart: no checkpoint [^ ]*/run/checkpoint[.]h5" ABSENT @OUT@/run
              ARGS run @DECK@ --out @OUT@/run --restart)
add_test(NAME deck_restart_corrupt
         COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> -DDECK=${TALUS_DECKS_DIR}/good/tiny_run.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/deck_restart_corrupt -P ${TALUS_DECKS_DIR}/restart_corrupt.cmake)
set_tests_properties(deck_restart_corrupt PROPERTIES LABELS unit ENVIRONMENT "${TALUS_TEST_ENV}")
# A checkpoint of an older talus (a narrower series): resumed where the columns can be placed,
# refused with exit 2 where they cannot.
add_test(NAME deck_restart_old_series
         COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> -DH5EDIT=$<TARGET_FILE:h5_edit>
                 -DDECK=${TALUS_DECKS_DIR}/good/tiny_run.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/deck_restart_old_series -P ${TALUS_DECKS_DIR}/restart_old_series.cmake)
set_tests_properties(deck_restart_old_series PROPERTIES LABELS unit ENVIRONMENT "${TALUS_TEST_ENV}")

# 4. --set overrides are validated like deck values.
set(_good ${TALUS_DECKS_DIR}/good/minimal.yaml)
macro(deck_set_test name rc regex)
  talus_deck_test(deck_set_${name} DECK ${_good} EXPECT_RC ${rc} REGEX "${regex}" LABELS unit
                  ARGS check @DECK@ ${ARGN})
endmacro()
deck_set_test(unknown_key 2 "key 'nscd/tolerance': unknown key" --set nscd/tolerance=1e-6)
deck_set_test(unknown_section 2 "key 'output/dir': unknown key" --set output/dir=x)
deck_set_test(misspelt_key 2 "key 'physics/gravty': unknown key. did you mean 'physics/gravity'[?]"
              --set physics/gravty=[0,-9.81])
deck_set_test(no_equals 2 "--set 'nscd/dt': expected key/path=value" --set nscd/dt)
deck_set_test(section 2 "key 'nscd': cannot set a section" --set nscd=1)
deck_set_test(bad_enum 2 "key 'nscd/solver': 'sor' is not one of: gauss_seidel, jacobi"
              --set nscd/solver=sor)
deck_set_test(out_of_range 2 "key 'nscd/dt': value -1 is out of range" --set nscd/dt=-1)
deck_set_test(nan 2 "key 'nscd/dt': expected a finite number" --set nscd/dt=nan)
deck_set_test(not_a_number 2 "key 'nscd/dt': expected a number" --set nscd/dt=fast)
deck_set_test(integer_fraction 2 "key 'run/seed': expected an integer" --set run/seed=1.5)
deck_set_test(bad_bool 2 "key 'run/plot': expected true or false" --set run/plot=maybe)
deck_set_test(array_length 2 "key 'physics/gravity': expected 2 numbers, got 3"
              --set physics/gravity=[0,-9.81,0])
deck_set_test(array_garbage 2 "key 'physics/gravity': expected a list of numbers"
              --set physics/gravity=[0,-9.81x])
deck_set_test(valid 0 "minimal[.]yaml: ok" --set nscd/dt=2e-4 --set=nscd/solver=gauss_seidel
              --set physics/gravity=[0,-9.81] --set run/plot=true)

# 5. The schema printed by `talus defaults` is itself a valid deck, and stdout holds
# nothing else: also without OMP_PROC_BIND/OMP_PLACES (a new user's environment) and
# oversubscribed (Kokkos then warns with printf).
foreach(variant "" _no_omp_env _oversubscribed)
  set(name deck_defaults_roundtrip${variant})
  set(opts)
  if(variant)
    list(APPEND opts -DCLEAN_ENV=ON)
  endif()
  if(variant STREQUAL "_oversubscribed")
    list(APPEND opts -DOVERSUBSCRIBE=ON)
  endif()
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/${name}
                   ${opts} -P ${TALUS_DECKS_DIR}/defaults_roundtrip.cmake)
  set_tests_properties(${name} PROPERTIES LABELS unit ENVIRONMENT "${TALUS_TEST_ENV}")
endforeach()

# 6. Other command-line errors and --version.
deck_cli_test(deck_missing_file EXPECT_RC 2
              REGEX "deck [^ ]*/no_such_deck[.]yaml: cannot open the file"
              ARGS check @OUT@/no_such_deck.yaml)
deck_cli_test(deck_check_needs_deck EXPECT_RC 2 REGEX "check needs a deck file" ARGS check)
deck_cli_test(deck_unknown_command EXPECT_RC 2 REGEX "unknown command 'frobnicate'" ARGS frobnicate)
deck_cli_test(deck_unknown_option EXPECT_RC 2 REGEX "unknown option --bogus"
              DECK ${_good} ARGS check @DECK@ --bogus)
deck_cli_test(deck_version EXPECT_RC 0 REGEX "execution space: .*MPI ranks: 1" ARGS --version)
deck_cli_test(deck_version_threads EXPECT_RC 0 REGEX "execution space: [^,]*, concurrency 2[^0-9]"
              ARGS --kokkos-threads=2 --version)
deck_cli_test(deck_check_directory EXPECT_RC 2 REGEX "deck [^ ]*/decks/bad: "
              ARGS check ${TALUS_DECKS_DIR}/bad)

# 7. The resolved deck.yaml written by `talus run` is a valid, exact deck.
add_test(NAME deck_run_resolved_deck_roundtrip
         COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> -DDECK=${TALUS_DECKS_DIR}/good/tiny_run.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/deck_run_resolved_deck_roundtrip
                 -P ${TALUS_DECKS_DIR}/resolved_deck_roundtrip.cmake)
set_tests_properties(deck_run_resolved_deck_roundtrip PROPERTIES LABELS unit ENVIRONMENT "${TALUS_TEST_ENV}"
                     TIMEOUT 300)

# 8. The fluid section: a bad value of each kind of key (enum, number range, number, integer,
# flag, array length, array of words, named boundary item) on a valid fluid deck, sizes the
# schema's ranges let through at 0, and a mesh file gmsh cannot read (a binary deck) or that
# does not exist. "FLUID_SET key=value regex" pairs; the fluid/belos and fluid/ifpack2
# sublists are judged by Belos and Ifpack2 (bad/belos_*.yaml, bad/ifpack2_*.yaml, bad/krylov_*).
set(_fluid ${CMAKE_SOURCE_DIR}/inputs/fluid_rest.yaml)
set(_raw_binary ${TALUS_DECKS_DIR}/raw/binary.yaml)
foreach(case
    "case|fluid/case=lake|key 'fluid/case': 'lake' is not one of"
    "pressure_form|fluid/pressure_form=gauge|key 'fluid/pressure_form': 'gauge' is not one of"
    "density_range|fluid/density=-1|key 'fluid/density': value -1 is out of range"
    "density_zero|fluid/density=0|key 'fluid/density': must be above 0"
    "viscosity_word|fluid/viscosity=thick|key 'fluid/viscosity': expected a number"
    "dt_zero|fluid/dt=0|key 'fluid/dt': must be above 0"
    "gravity_length|fluid/gravity=[0]|key 'fluid/gravity': expected 2 numbers, got 1"
    "steady_flag|fluid/steady=maybe|key 'fluid/steady': expected true or false"
    "output_every|fluid/output_every=-2|key 'fluid/output_every': value -2 is out of range"
    "nonlinear_tol|fluid/nonlinear/tol=2|key 'fluid/nonlinear/tol': value 2 is out of range"
    "nonlinear_iterations|fluid/nonlinear/max_iterations=0|key 'fluid/nonlinear/max_iterations': value 0 is out of range"
    "nonlinear_method|fluid/nonlinear/method=secant|key 'fluid/nonlinear/method': 'secant' is not one of"
    "stabilization|fluid/stabilization/supg=1e3|key 'fluid/stabilization/supg': value 1000 is out of range"
    "solver|fluid/solver=lu|key 'fluid/solver': 'lu' is not one of"
    "preconditioner|fluid/preconditioner=AMG|key 'fluid/preconditioner': 'AMG' is not one of"
    "verbose|fluid/verbose=2|key 'fluid/verbose': expected true or false"
    "mesh_type|fluid/mesh/type=circle|key 'fluid/mesh/type': 'circle' is not one of"
    "mesh_h_zero|fluid/mesh/h=0|key 'fluid/mesh/h': must be above 0"
    "mesh_cells|fluid/mesh/cells=[10,10,10]|key 'fluid/mesh/cells': expected 2 numbers, got 3"
    "bc_type|fluid/bc/top/type=wall|key 'fluid/bc/top/type': 'wall' is not one of"
    "bc_velocity|fluid/bc/top/velocity=[a,b]|key 'fluid/bc/top/velocity': expected a list of numbers"
    "bc_pressure|fluid/bc/top/pressure=high|key 'fluid/bc/top/pressure': expected a number"
    "pin_mode|fluid/pressure_pin/mode=always|key 'fluid/pressure_pin/mode': 'always' is not one of"
    "porosity_min|fluid/porosity_min=0|key 'fluid/porosity_min': value 0 is out of range"
    "porosity_base|fluid/porosity/base=1.5|key 'fluid/porosity/base': value 1.5 is out of range")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 kv)
  list(GET parts 2 regex)
  talus_deck_test(deck_fluid_${name} DECK ${_fluid} EXPECT_RC 2 REGEX "fluid_rest[.]yaml.*: ${regex}" LABELS unit
                  ARGS check @DECK@ --set ${kv})
endforeach()
deck_cli_test(deck_fluid_mesh_file_unreadable DECK ${_fluid} EXPECT_RC 2
              REGEX "key 'fluid/mesh/file': gmsh cannot read '[^']*raw/binary[.]yaml'" ABSENT @OUT@/run
              ARGS run @DECK@ --out @OUT@/run --set fluid/mesh/type=file --set fluid/mesh/file=${_raw_binary})
deck_cli_test(deck_fluid_mesh_file_missing DECK ${_fluid} EXPECT_RC 2
              REGEX "key 'fluid/mesh/file': gmsh cannot read '[^']*no_such[.]msh': no such file"
              ARGS check @DECK@ --set fluid/mesh/type=file --set fluid/mesh/file=@OUT@/no_such.msh)
# Meshes read from gmsh files (tests/decks/meshes/): a flat triangle, a boundary edge on a
# node of no triangle, boundary conditions on groups the file lacks; and a sound one runs.
set(_msh ${TALUS_DECKS_DIR}/meshes)
deck_cli_test(deck_fluid_mesh_flat_triangle DECK ${_fluid} EXPECT_RC 2
              REGEX "key 'fluid/mesh/file': '[^']*flat_triangle[.]msh' is not a usable mesh: triangle 5 has zero area [(]nodes 1 2 5: repeated or in a line[)]"
              ARGS check @DECK@ --set fluid/mesh/type=file --set fluid/mesh/file=${_msh}/flat_triangle.msh)
deck_cli_test(deck_fluid_mesh_stray_edge DECK ${_fluid} EXPECT_RC 2
              REGEX "key 'fluid/mesh/file': '[^']*stray_edge[.]msh' is not a usable mesh: boundary group 'walls': node 9 is on no triangle"
              ARGS check @DECK@ --set fluid/mesh/type=file --set fluid/mesh/file=${_msh}/stray_edge.msh)
deck_cli_test(deck_fluid_mesh_file_groups DECK ${_fluid} EXPECT_RC 2
              REGEX "key 'fluid/bc/bottom': no boundary group of that name in the mesh [(]have: floor walls[)]"
              ARGS run @DECK@ --out @OUT@/run --set fluid/mesh/type=file --set fluid/mesh/file=${_msh}/square.msh)
deck_cli_test(deck_fluid_mesh_file_runs DECK ${_msh}/square_rest.yaml EXPECT_RC 0
              REGEX "fluid step t=0.02: 0 nonlinear iterations" ARGS run @DECK@ --out @OUT@/run --set fluid/mesh/file=${_msh}/square.msh)
deck_cli_test(deck_run_bad_belos_writes_nothing DECK ${TALUS_DECKS_DIR}/bad/belos_unknown_key.yaml EXPECT_RC 2
              REGEX "key 'fluid/belos/Maximum Iteration': not a parameter of Belos GMRES" ABSENT @OUT@/run
              ARGS run @DECK@ --out @OUT@/run)
# --set reaches into the sublists passed to Belos and Ifpack2 (keys with spaces included), and
# their validators judge what it sets.
add_test(NAME deck_set_belos_key
         COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> -DDECK=${_fluid}
                 "-DSETS=fluid/solver=belos|fluid/belos/Convergence Tolerance=1e-3|fluid/belos/Maximum Iterations=50"
                 "-DLINES=  fluid: |    solver: belos|      Convergence Tolerance: 0[.]0010*|      Maximum Iterations: 50"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/resolved.cmake)
set_tests_properties(deck_set_belos_key PROPERTIES LABELS unit ENVIRONMENT "${TALUS_TEST_ENV}")
deck_cli_test(deck_set_belos_key_judged DECK ${_fluid} EXPECT_RC 2
              REGEX "key 'fluid/belos/Maximum Iteration': not a parameter of Belos GMRES"
              ARGS check @DECK@ --set fluid/solver=belos "--set" "fluid/belos/Maximum Iteration=50")
deck_cli_test(deck_set_belos_key_typed DECK ${_fluid} EXPECT_RC 2
              REGEX "key .fluid/belos/Convergence Tolerance.: expected a double [(]Belos GMRES[)], got a string"
              ARGS check @DECK@ --set fluid/solver=belos "--set" "fluid/belos/Convergence Tolerance=tight")
# An output folder under /proc cannot be made: exit 1 with the reason.
deck_cli_test(deck_run_out_under_proc DECK ${TALUS_DECKS_DIR}/good/tiny_run.yaml EXPECT_RC 1
              REGEX "talus: error: .*cannot create directories.*/proc/talus_no_such_run" ARGS run @DECK@ --out /proc/talus_no_such_run)

# --restart with a changed deck: refused, naming the keys, the folder untouched (run/* may change).
add_test(NAME deck_restart_changed_deck
         COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> -DDECK=${CMAKE_SOURCE_DIR}/inputs/validation/free_fall.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/restart_changed -P ${CMAKE_CURRENT_SOURCE_DIR}/restart_changed.cmake)
set_tests_properties(deck_restart_changed_deck PROPERTIES LABELS unit ENVIRONMENT "${TALUS_TEST_ENV}")

# Columns that cannot be: narrower than a grain, a floor shorter than one, more grains than a
# run holds (answered before allocating).
set(_col ${CMAKE_SOURCE_DIR}/tests/decks_ok/tiny_column.yaml)
talus_deck_test(deck_column_narrower_than_grain DECK ${_col} EXPECT_RC 2 WHOLE_LINE LABELS unit
                REGEX "talus: deck [^ ]*tiny_column[.]yaml: key 'column/width': 0[.]005 m is narrower than a grain [(]up to 0[.]00903 m long[)]: no column can stand in it"
                ARGS check @DECK@ --set column/width=0.005)
talus_deck_test(deck_column_floor_shorter_than_grain DECK ${_col} EXPECT_RC 2 WHOLE_LINE LABELS unit
                REGEX "talus: deck [^ ]*tiny_column[.]yaml: key 'column/floor_length': 0[.]001 m is shorter than a grain [(]0[.]00903 m[)]"
                ARGS check @DECK@ --set column/floor_length=0.001)
talus_deck_test(deck_column_too_many_grains DECK ${_col} EXPECT_RC 2 WHOLE_LINE LABELS unit
                REGEX "talus: deck [^ ]*tiny_column[.]yaml: key 'column/aspect_ratio': about 8[.]07e[+]09 grains [(]column/width 50 m, H0/L0 50[)]: more than the 2e[+]07 a run can hold"
                ARGS run @DECK@ --out @OUT@/run --set column/width=50 --set column/aspect_ratio=50)
# Two runs into one --out at once: a lock (tests/decks/out_lock.sh).
add_test(NAME deck_out_lock
         COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/out_lock.sh $<TARGET_FILE:talus>
                 ${CMAKE_SOURCE_DIR}/inputs/validation/free_fall.yaml ${CMAKE_CURRENT_BINARY_DIR}/out/out_lock)
set_tests_properties(deck_out_lock PROPERTIES LABELS unit ENVIRONMENT "${TALUS_TEST_ENV}" TIMEOUT 120)
