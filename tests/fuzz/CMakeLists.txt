# Deck fuzzing (docs/reliability.md): mutations of every deck in inputs/ and the good test
# decks, loaded and validated in process. The short campaign runs with the unit tests; the
# corpus of inputs that once broke the contract is replayed as a regression.
add_executable(deck_fuzz deck_fuzz.cpp)
target_link_libraries(deck_fuzz PRIVATE talus_lib)
file(GLOB_RECURSE TALUS_FUZZ_SEEDS ${CMAKE_SOURCE_DIR}/inputs/*.yaml ${CMAKE_SOURCE_DIR}/tests/decks/good/*.yaml)
list(FILTER TALUS_FUZZ_SEEDS EXCLUDE REGEX "/inputs/study/")  # study descriptions, not decks (tests/study)
add_test(NAME deck_fuzz_short COMMAND deck_fuzz --iterations 10000 --seed 1 ${TALUS_FUZZ_SEEDS})
set_tests_properties(deck_fuzz_short PROPERTIES LABELS unit TIMEOUT 600 ENVIRONMENT "${TALUS_TEST_ENV}")
add_test(NAME deck_fuzz_long COMMAND deck_fuzz --iterations 200000 --seed 2 ${TALUS_FUZZ_SEEDS})
set_tests_properties(deck_fuzz_long PROPERTIES LABELS "slow;fuzz" TIMEOUT 3600 ENVIRONMENT "${TALUS_TEST_ENV}")
# A sample of the accepted decks run for a few steps (not only loaded): derived from the small
# decks, whose runs take seconds; exit 0, 1 or 2 with a message, never a crash, a hang or a
# sanitizer report (cmake/sanitize.sh runs it with every talus object instrumented).
set(TALUS_FUZZ_RUN_SEEDS ${CMAKE_SOURCE_DIR}/tests/decks_ok/tiny_column.yaml ${CMAKE_SOURCE_DIR}/tests/extremes/column.yaml
    ${CMAKE_SOURCE_DIR}/tests/extremes/immersed.yaml ${CMAKE_SOURCE_DIR}/tests/extremes/one_grain.yaml
    ${CMAKE_SOURCE_DIR}/inputs/validation/stack.yaml ${CMAKE_SOURCE_DIR}/inputs/validation/incline_slide.yaml
    ${CMAKE_SOURCE_DIR}/inputs/fluid_cavity.yaml)
add_test(NAME deck_fuzz_run_accepted
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_accepted.py --fuzz $<TARGET_FILE:deck_fuzz>
                 --talus $<TARGET_FILE:talus> --out ${CMAKE_CURRENT_BINARY_DIR}/out/run_accepted --count 40 --seed 5
                 ${TALUS_FUZZ_RUN_SEEDS})
set_tests_properties(deck_fuzz_run_accepted PROPERTIES LABELS "unit;fuzz" TIMEOUT 1800 ENVIRONMENT "${TALUS_TEST_ENV}")
# Inputs that once broke talus (tests/decks/bad, each fixed in its time) and any the fuzzer
# finds (saved with --save into tests/fuzz/corpus/), replayed under the same contract.
file(GLOB TALUS_FUZZ_CORPUS ${CMAKE_SOURCE_DIR}/tests/decks/bad/* ${CMAKE_CURRENT_SOURCE_DIR}/corpus/*)
add_test(NAME deck_fuzz_corpus COMMAND deck_fuzz --replay ${TALUS_FUZZ_CORPUS})
set_tests_properties(deck_fuzz_corpus PROPERTIES LABELS unit ENVIRONMENT "${TALUS_TEST_ENV}")

# The same fuzzer with the deck reader and validator built under AddressSanitizer and
# UBSan (the rest of talus and Trilinos are linked uninstrumented): a memory error or
# undefined behaviour in the code that reads untrusted text aborts the test.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=address,undefined")
set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=address,undefined")
check_cxx_source_compiles("int main() { return 0; }" TALUS_HAVE_SANITIZERS)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(TALUS_HAVE_SANITIZERS)
  set(_deck_sources ${CMAKE_SOURCE_DIR}/src/core/deck.cpp ${CMAKE_SOURCE_DIR}/src/core/schema.cpp
      ${CMAKE_SOURCE_DIR}/src/core/presets.cpp ${CMAKE_SOURCE_DIR}/src/fluid/fluid_schema.cpp)
  # talus' objects but its own (instrumented) builds of the deck sources.
  set(_deck_objects "/(deck|schema|presets|fluid_schema)\\.cpp\\.o$")
  add_executable(deck_fuzz_asan deck_fuzz.cpp ${_deck_sources}
                 "$<FILTER:${TALUS_OBJECTS},EXCLUDE,${_deck_objects}>")
  target_link_libraries(deck_fuzz_asan PRIVATE talus_deps)
  target_include_directories(deck_fuzz_asan PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR})
  target_compile_options(deck_fuzz_asan PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(deck_fuzz_asan PRIVATE -fsanitize=address,undefined)
  # Leaks of the libraries' one-time allocations (MPI, Teuchos) are not the deck reader's.
  add_test(NAME deck_fuzz_sanitized COMMAND deck_fuzz_asan --iterations 3000 --seed 3 ${TALUS_FUZZ_SEEDS})
  set_tests_properties(deck_fuzz_sanitized PROPERTIES LABELS unit TIMEOUT 900
                       ENVIRONMENT "${TALUS_TEST_ENV};ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
