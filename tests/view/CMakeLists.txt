# The interactive pages view.html (apps/view/, docs/figures.md): their data, hostile inputs and
# sizes without a browser; the run and campaign pages in headless Chromium (Debian's chromium,
# cmake/deps.sh test) with every request refused. The browser tests report themselves skipped
# (exit 77, "Skipped" in ctest) only when /usr/bin/chromium is absent. Screenshots and the
# measured figures go to <build>/tests/view/artefacts/ (the CI artefacts).
if(NOT AUVLOS_BUILD_APPS OR NOT TARGET auvsim OR NOT TARGET auvcampaign)
  return()
endif()
set(AUVLOS_VIEW_PYTHON /usr/bin/python3 CACHE FILEPATH "Python for the page and its tests")
if(NOT EXISTS ${AUVLOS_VIEW_PYTHON})
  message(STATUS "auvlos: no ${AUVLOS_VIEW_PYTHON}; the page tests are left out")
  return()
endif()
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_view.py)
set(artefacts ${CMAKE_CURRENT_BINARY_DIR}/artefacts)
file(MAKE_DIRECTORY ${artefacts})
set(auvview ${PROJECT_BINARY_DIR}/apps/view/auvview)

add_test(NAME view_page_data_path_flown_decimation_and_bad_input
         COMMAND ${AUVLOS_VIEW_PYTHON} ${check} data ${PROJECT_SOURCE_DIR} $<TARGET_FILE:auvsim> ${auvview})
add_test(NAME view_run_page_in_headless_chromium
         COMMAND ${AUVLOS_VIEW_PYTHON} ${check} run ${PROJECT_SOURCE_DIR} $<TARGET_FILE:auvsim> ${artefacts})
add_test(NAME view_campaign_page_in_headless_chromium
         COMMAND ${AUVLOS_VIEW_PYTHON} ${check} campaign ${PROJECT_SOURCE_DIR} $<TARGET_FILE:auvcampaign> ${artefacts})
set_tests_properties(view_page_data_path_flown_decimation_and_bad_input view_run_page_in_headless_chromium
                     view_campaign_page_in_headless_chromium
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS view)
set_tests_properties(view_run_page_in_headless_chromium view_campaign_page_in_headless_chromium
                     PROPERTIES RESOURCE_LOCK view_figures)
# The page of 1,000 runs: a size, the same in every build, so not in the sanitizer build (where
# the 1,000 runs alone take longer than the test may).
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
  add_test(NAME view_1000_run_campaign_page_under_10_MB
           COMMAND ${AUVLOS_VIEW_PYTHON} ${check} size ${PROJECT_SOURCE_DIR} $<TARGET_FILE:auvcampaign> ${auvview}
                   ${artefacts})
  set_tests_properties(view_1000_run_campaign_page_under_10_MB
                       PROPERTIES TIMEOUT 900 LABELS view RESOURCE_LOCK view_figures)
endif()
# The two browser tests write view_figures.json in turn.
set_tests_properties(view_campaign_page_in_headless_chromium PROPERTIES DEPENDS view_run_page_in_headless_chromium)

# The screenshots of docs/figures.md: drawn by the browser tests, copied by
#   cmake --build build/release --target view_docs_screenshots
# and checked to come from the page sources as they are (a hash in each PNG).
add_custom_target(view_docs_screenshots
  COMMAND ${AUVLOS_VIEW_PYTHON} ${check} run ${PROJECT_SOURCE_DIR} $<TARGET_FILE:auvsim> ${artefacts}
  COMMAND ${AUVLOS_VIEW_PYTHON} ${check} campaign ${PROJECT_SOURCE_DIR} $<TARGET_FILE:auvcampaign> ${artefacts}
  COMMAND ${AUVLOS_VIEW_PYTHON} ${check} size ${PROJECT_SOURCE_DIR} $<TARGET_FILE:auvcampaign> ${auvview} ${artefacts}
  COMMAND ${AUVLOS_VIEW_PYTHON} ${check} docs ${PROJECT_SOURCE_DIR} ${artefacts}
  DEPENDS auvsim auvcampaign auvview_files VERBATIM USES_TERMINAL)
add_test(NAME view_docs_screenshots_come_from_the_page_sources
         COMMAND ${AUVLOS_VIEW_PYTHON} ${check} docs-check ${PROJECT_SOURCE_DIR})
set_tests_properties(view_docs_screenshots_come_from_the_page_sources PROPERTIES LABELS view TIMEOUT 60)
