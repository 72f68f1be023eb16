# The PNG figures: auvfields + plot_fields.py (seed Fig. 1-4) and plot_run.py on a synthetic
# run log. Test names without spaces (CMake 3.16 policy). Skipped (code 77) when Debian's /usr/bin/python3 has no matplotlib/numpy.
if(NOT AUVLOS_BUILD_APPS OR NOT TARGET auvfields)
  return()
endif()
set(AUVLOS_PLOT_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with matplotlib for the figure tests")
if(NOT EXISTS ${AUVLOS_PLOT_PYTHON})
  message(STATUS "auvlos: no ${AUVLOS_PLOT_PYTHON}; the figure tests are left out")
  return()
endif()
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_plots.py)

add_test(NAME plots_field_grids_and_figures
         COMMAND ${AUVLOS_PLOT_PYTHON} ${check} fields ${PROJECT_SOURCE_DIR} $<TARGET_FILE:auvfields>)
add_test(NAME plots_run_figures_from_a_synthetic_log
         COMMAND ${AUVLOS_PLOT_PYTHON} ${check} run ${PROJECT_SOURCE_DIR})
add_test(NAME plots_garbled_input_exits_2_with_one_message
         COMMAND ${AUVLOS_PLOT_PYTHON} ${check} bad ${PROJECT_SOURCE_DIR} $<TARGET_FILE:auvfields>)
if(TARGET auvsim)
  add_test(NAME plots_draw_the_path_flown_user_scenario_set_and_planner
           COMMAND ${AUVLOS_PLOT_PYTHON} ${check} flown ${PROJECT_SOURCE_DIR} $<TARGET_FILE:auvsim>)
  set_tests_properties(plots_draw_the_path_flown_user_scenario_set_and_planner
                       PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS plots)
endif()
set_tests_properties(plots_field_grids_and_figures plots_run_figures_from_a_synthetic_log
                     plots_garbled_input_exits_2_with_one_message
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS plots)
