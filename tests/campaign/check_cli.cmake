# cmake -DEXE=auvcampaign -DMODE=bad -DEXPECT=text -DARGS=a;b -P check_cli.cmake
#   the command exits 2 and its stderr contains EXPECT
# cmake -DEXE=auvcampaign -DMODE=merge -DSCENARIO=file -DWORK=dir -P check_cli.cmake
#   a short campaign run whole and as two shards: the merged kpi.csv and summary.json equal
#   the whole run's byte for byte, and a merge of one shard of two exits 2
if(MODE STREQUAL "bad")
  execute_process(COMMAND ${EXE} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "expected exit code 2, got '${rc}'\nstdout: ${out}\nstderr: ${err}")
  endif()
  string(FIND "${err}" "${EXPECT}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "stderr does not say '${EXPECT}':\n${err}")
  endif()
elseif(MODE STREQUAL "merge")
  set(common ${SCENARIO} --runs 5 --seed 11 --set sim.t_max_s=20 --no-plots --quiet --threads 2)
  file(REMOVE_RECURSE ${WORK}/cli_whole ${WORK}/cli_shard0 ${WORK}/cli_shard1 ${WORK}/cli_merged)
  foreach(run "whole;0/1" "shard0;0/2" "shard1;1/2")
    list(GET run 0 dir)
    list(GET run 1 shard)
    execute_process(COMMAND ${EXE} ${common} --shard ${shard} --out ${WORK}/cli_${dir} RESULT_VARIABLE rc
                    ERROR_VARIABLE err)
    if(NOT rc EQUAL 1)  # 20 s is too short to complete: every run ends at the time limit
      message(FATAL_ERROR "campaign ${dir} exited '${rc}' (expected 1): ${err}")
    endif()
  endforeach()
  execute_process(COMMAND ${EXE} merge ${WORK}/cli_shard1 ${WORK}/cli_shard0 --out ${WORK}/cli_merged --no-plots
                          --quiet RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 1)
    message(FATAL_ERROR "merge exited '${rc}' (expected 1): ${err}")
  endif()
  foreach(f kpi.csv summary.json campaign.json)
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/cli_whole/${f} ${WORK}/cli_merged/${f}
                    RESULT_VARIABLE differ)
    if(differ)
      message(FATAL_ERROR "${f} of the merged shards differs from the whole run's")
    endif()
  endforeach()
  execute_process(COMMAND ${EXE} merge ${WORK}/cli_shard0 --out ${WORK}/cli_bad --quiet RESULT_VARIABLE rc
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "shard 1/2 is missing")
    message(FATAL_ERROR "merge of one of two shards: exit '${rc}' (expected 2), stderr: ${err}")
  endif()
else()
  message(FATAL_ERROR "MODE must be bad or merge")
endif()
