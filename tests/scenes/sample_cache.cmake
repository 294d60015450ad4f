# The sample cache is keyed by how the sample is made, not how it is spelt: a deck that
# moves nscd/tol but pins column/preparation_tol to the old value (as every accuracy preset
# does) reuses the sample; one that lets the preparation's tolerance move makes a new one.
#   cmake -DTALUS=exe -DDECK=column deck -DOUT=dir -P sample_cache.cmake
cmake_minimum_required(VERSION 3.18)
include(${CMAKE_CURRENT_LIST_DIR}/../summary.cmake)
file(REMOVE_RECURSE ${OUT})
set(common --quiet --set column/sample_dir=${OUT}/samples --set column/reuse_sample=true --set column/max_time=0.01
    --set run/snapshot_every=0 --set run/plot=false)
function(run_case name want)
  talus_run("${name}" run ${DECK} --out ${OUT}/${name} ${common} ${ARGN})
  file(READ ${OUT}/${name}/log.txt log)
  if(NOT log MATCHES "${want}")
    message(FATAL_ERROR "${name}: expected '${want}' in its log:\n${log}")
  endif()
  summary_value(${OUT}/${name} sample.state_hash h)
  set(hash_${name} ${h} PARENT_SCOPE)
  message(STATUS "${name}: ${want}, sample ${h}")
endfunction()
run_case(first "making the sample")
run_case(again "reusing sample")  # a reused sample is released from its saved positions
run_case(pinned "reusing sample" --set nscd/tol=1e-5 --set column/preparation_tol=1e-6)
run_case(preset "reusing sample" --set run/accuracy=accurate)
run_case(moved "making the sample" --set nscd/tol=1e-5)
if(NOT hash_pinned STREQUAL hash_again OR NOT hash_preset STREQUAL hash_again)
  message(FATAL_ERROR "the reused samples differ: ${hash_again} ${hash_pinned} ${hash_preset}")
endif()
