# auvcampaign's command line: bad input exits 2 with a clear message; shards merged on the
# command line give the single run's files byte for byte.
if(NOT TARGET auvcampaign)
  return()
endif()
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
set(scenario ${PROJECT_SOURCE_DIR}/scenarios/three_wp.yaml)
function(auvcampaign_bad_input name expect)
  add_test(NAME auvcampaign_${name}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:auvcampaign> -DMODE=bad "-DEXPECT=${expect}"
                   "-DARGS=${ARGN}" -P ${check})
endfunction()
auvcampaign_bad_input(shard_3_of_2 "--shard '3/2': need 0 <= K < N" ${scenario} --runs 4 --shard 3/2)
auvcampaign_bad_input(runs_0 "--runs: must be >= 1" ${scenario} --runs 0)
auvcampaign_bad_input(missing_runs "missing --runs N" ${scenario})
auvcampaign_bad_input(bad_current_range "MIN must not exceed MAX" ${scenario} --runs 2
                      --current-speed-mps 0.5:0.1)
add_test(NAME auvcampaign_merge_equals_single
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:auvcampaign> -DMODE=merge -DSCENARIO=${scenario}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR} -P ${check})
