# A run that makes its sample and one that finds it in the cache collapse the same column the
# same way: the released column is the sample at rest in both, and the collapse's series rows
# (where the end conditions are asked) count from the release. The settling stages end at
# their time limit (1,000 steps each), so with run/series_every = 7 the first run releases
# between two rows of the preparation's count; the collapse ends at rest (collapse.at_rest).
#   cmake -DTALUS=exe -DDECK=column deck -DOUT=dir -P sample_reuse.cmake
cmake_minimum_required(VERSION 3.18)
include(${CMAKE_CURRENT_LIST_DIR}/../summary.cmake)
file(REMOVE_RECURSE ${OUT})
set(common --quiet --set column/sample_dir=${OUT}/samples --set column/reuse_sample=true --set run/series_every=7
    --set run/snapshot_every=0 --set run/plot=false --set column/settle_ke=1e-12 --set column/settle_max_time=0.2
    --set column/max_time=1.5)
talus_run("making the sample" run ${DECK} --out ${OUT}/made ${common})
talus_run("reusing the sample" run ${DECK} --out ${OUT}/reused ${common})
file(READ ${OUT}/reused/log.txt log)
if(NOT log MATCHES "reusing sample")
  message(FATAL_ERROR "the second run did not reuse the sample:\n${log}")
endif()
summary_value(${OUT}/made collapse.at_rest rest)
if(NOT rest EQUAL 1)
  message(FATAL_ERROR "the collapse should end at rest (column/rest_ke), not at column/max_time")
endif()
foreach(key state_hash sample.state_hash collapse.runout collapse.Hf_over_H0 collapse.t_r collapse.t_f
            energy.Ed_final fabric.anisotropy)
  summary_value(${OUT}/made ${key} a)
  summary_value(${OUT}/reused ${key} b)
  message(STATUS "${key}: made ${a}, reused ${b}")
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "${key} differs between the run that made its sample (${a}) and the one that reused it (${b})")
  endif()
endforeach()
