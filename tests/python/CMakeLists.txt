# The Python module's pytest suites (python/, docs/python.md), one ctest each, run by Debian's
# interpreter against the module in the build tree. Where the module is not built (no
# pybind11) or the interpreter lacks NumPy or pytest, each test reports a skip (code 77)
# naming what is missing. A suite that skips any of its tests (pytest.skip, importorskip)
# exits 77 too (conftest.py), so ctest counts it as skipped rather than passed.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
  return()  # sanitizer builds leave the module out (python/CMakeLists.txt)
endif()
set(AUVLOS_PYTEST_FILES
  test_run_matches_auvsim
  test_loader_messages
  test_log_columns
  test_closed_loop
  test_campaign
  test_module_docs
  test_example
  test_install
  test_runs_release_the_gil
  test_run_interrupt
  test_view)
set(skip "")
if(NOT TARGET auvlos_python)
  set(skip "the Python module is not built (AUVLOS_BUILD_PYTHON off, or no pybind11: cmake/deps.sh python)")
else()
  execute_process(COMMAND "${Python_EXECUTABLE}" -c "import numpy, pytest"
                  RESULT_VARIABLE missing OUTPUT_QUIET ERROR_QUIET)
  if(missing)
    set(skip "${Python_EXECUTABLE} has no numpy or pytest (Debian python3-numpy, python3-pytest)")
  endif()
endif()
foreach(name IN LISTS AUVLOS_PYTEST_FILES)
  if(skip)
    add_test(NAME python_${name}
             COMMAND ${CMAKE_COMMAND} -E echo "skipped: ${skip}")
    set_tests_properties(python_${name} PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: " LABELS python)
    continue()
  endif()
  add_test(NAME python_${name}
           COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider
                   "${CMAKE_CURRENT_SOURCE_DIR}/${name}.py"
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(python_${name} PROPERTIES
    LABELS python TIMEOUT 300 SKIP_RETURN_CODE 77
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=$<TARGET_FILE_DIR:auvlos_python>;MPLBACKEND=Agg;AUVLOS_SOURCE_DIR=${PROJECT_SOURCE_DIR};AUVLOS_BUILD_DIR=${PROJECT_BINARY_DIR};AUVLOS_CMAKE=${CMAKE_COMMAND};AUVLOS_PYTHON_INSTALL_DIR=${AUVLOS_PYTHON_INSTALL_DIR};AUVLOS_AUVSIM=$<$<TARGET_EXISTS:auvsim>:$<TARGET_FILE:auvsim>>;AUVLOS_AUVCAMPAIGN=$<$<TARGET_EXISTS:auvcampaign>:$<TARGET_FILE:auvcampaign>>")
endforeach()
