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
# Hostile and absurd flags: parsed strictly, bounded, and checked against the scenario's ranges.
auvcampaign_bad_input(runs_negative_spaced "--runs: not a whole number: ' -1'" ${scenario} "--runs= -1")
auvcampaign_bad_input(runs_huge "--runs: must be >= 1 and <= 1000000 (got 1000000000)" ${scenario} --runs 1000000000)
auvcampaign_bad_input(runs_overflow "--runs: must be >= 1 and <= 1000000 (got 99999999999999999999999)" ${scenario}
                      --runs 99999999999999999999999)
auvcampaign_bad_input(threads_huge "--threads: must be >= 1 and <= 1024" ${scenario} --runs 2 --threads 100000)
auvcampaign_bad_input(current_speed_absurd "--current-speed-mps: must be >= 0 and <= 1e+09 (got 1e300)" ${scenario}
                      --runs 2 --current-speed-mps 0:1e300)
auvcampaign_bad_input(current_speed_out_of_scenario_range "key 'current.speed_mps': must be [0, 3] (got 5)" ${scenario}
                      --runs 2 --current-speed-mps 0:5)
auvcampaign_bad_input(heading_out_of_range "--heading-deg: must be >= 0 and <= 360" ${scenario} --runs 2
                      --heading-deg 1e300)
auvcampaign_bad_input(depth_negative "--depth-m: must be >= 0 and <= 1e+06 (got -1)" ${scenario} --runs 2
                      --depth-m -1)
auvcampaign_bad_input(current_direction_out_of_range "--current-direction-deg: must be >= 0 and <= 360 (got 400)"
                      ${scenario} --runs 2 --current-direction-deg 400)
auvcampaign_bad_input(position_out_of_range "key 'initial.position_ned_m[0]': must be [-1e+06, 1e+06]" ${scenario}
                      --runs 2 --set "initial.position_ned_m=[10, 0, 5]" --position-m 999999.5)
auvcampaign_bad_input(shard_huge "--shard '0/999999999': at most 1000000 shards" ${scenario} --runs 2
                      --shard 0/999999999)
auvcampaign_bad_input(merge_folder_missing "cannot open the campaign file" merge ${CMAKE_CURRENT_BINARY_DIR}/nowhere
                      --out ${CMAKE_CURRENT_BINARY_DIR}/merged_nowhere)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/a_file "not a folder\n")
add_test(NAME auvcampaign_output_folder_is_a_file
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:auvcampaign> -DMODE=bad -DCODE=3
                 "-DEXPECT=a_file is a file, not a folder"
                 "-DARGS=${scenario};--runs;1;--set;sim.t_max_s=5;--out;${CMAKE_CURRENT_BINARY_DIR}/a_file/sub"
                 -P ${check})
add_test(NAME auvcampaign_hostile_names_and_concurrent_runs
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:auvcampaign> -DMODE=hostile -DWORK=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${check})
if(EXISTS /usr/bin/python3)
  add_test(NAME auvcampaign_sigterm_keeps_runs_resume_threads_progress
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_resume.py $<TARGET_FILE:auvcampaign> ${scenario}
                   ${CMAKE_CURRENT_BINARY_DIR}/resume)
  set_tests_properties(auvcampaign_sigterm_keeps_runs_resume_threads_progress PROPERTIES TIMEOUT 300)
endif()
# A real single-node Slurm (munged, slurmctld, slurmd started and stopped by the test): the
# job array of docs/slurm/ and its merge equal the unsharded run. Skipped, saying why, where
# the Slurm or MUNGE programs are missing (cmake/deps.sh slurm installs them).
if(EXISTS /usr/bin/python3)
  add_test(NAME auvcampaign_slurm_array_and_merge_equal_unsharded
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_slurm.py $<TARGET_FILE:auvcampaign> ${scenario}
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm)
  set_tests_properties(auvcampaign_slurm_array_and_merge_equal_unsharded PROPERTIES
                       SKIP_RETURN_CODE 77 TIMEOUT 400 RUN_SERIAL TRUE)
endif()
