# The Python extension module `auvlos` (pybind11): the simulator (scenarios, runs, campaigns,
# the plant) and the core tick step by step, for Debian's interpreter. See docs/python.md.
#
# The interpreter is AUVLOS_PYTHON (default /usr/bin/python3, where Debian's pybind11 and
# NumPy live), not the first python3 on PATH. Without pybind11 the module is left out with a
# note; the rest of the build does not change.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
  # An instrumented extension needs the sanitizer runtime preloaded into the interpreter.
  message(STATUS "auvlos: sanitizer build; the Python module is left out")
  return()
endif()
set(AUVLOS_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter the module is built for")
if(NOT EXISTS "${AUVLOS_PYTHON}")
  message(STATUS "auvlos: no ${AUVLOS_PYTHON}; the Python module is left out (AUVLOS_PYTHON names another)")
  return()
endif()
set(Python_EXECUTABLE "${AUVLOS_PYTHON}" CACHE FILEPATH "Python interpreter (from AUVLOS_PYTHON)" FORCE)
set(Python_FIND_STRATEGY LOCATION)
set(Python_FIND_VIRTUALENV STANDARD)
find_package(Python 3.8 COMPONENTS Interpreter Development.Module QUIET)
if(NOT Python_FOUND)
  message(STATUS "auvlos: no Python development files for ${AUVLOS_PYTHON} (Debian python3-dev); "
                 "the Python module is left out")
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET
             HINTS /usr/lib/python3/dist-packages/pybind11/share/cmake/pybind11)
if(NOT pybind11_FOUND)
  message(STATUS "auvlos: pybind11 not found (Debian pybind11-dev; cmake/deps.sh python); "
                 "the Python module is left out")
  return()
endif()
message(STATUS "auvlos: Python module for ${Python_EXECUTABLE} (${Python_VERSION}), pybind11 ${pybind11_VERSION}")

# The simulator library goes into a shared object.
set_target_properties(auvlos_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)

pybind11_add_module(auvlos_python MODULE NO_EXTRAS
  src/module.cpp
  src/convert.cpp
  src/sim_bindings.cpp
  src/scenario_bindings.cpp
  src/run_bindings.cpp
  src/campaign_bindings.cpp
  src/log_arrays.cpp
  src/plant_bindings.cpp
  src/core_bindings.cpp)
set_target_properties(auvlos_python PROPERTIES OUTPUT_NAME auvlos
                                               LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/site")
target_link_libraries(auvlos_python PRIVATE auvlos::sim)
target_compile_definitions(auvlos_python PRIVATE AUVLOS_VERSION="${PROJECT_VERSION}")
auvlos_set_warnings(auvlos_python)
# The stub sits next to the module in the build tree too, so the tests see what users see.
add_custom_command(OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/site/auvlos.pyi"
  COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/auvlos.pyi" "${CMAKE_CURRENT_BINARY_DIR}/site/auvlos.pyi"
  DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/auvlos.pyi" VERBATIM)
add_custom_target(auvlos_python_stub DEPENDS "${CMAKE_CURRENT_BINARY_DIR}/site/auvlos.pyi")
add_dependencies(auvlos_python auvlos_python_stub)
# auvlos.view(result) is the page generator of the tools (apps/view/auvview.py), as the package
# auvlos_view beside the module: its __init__.py, with the files it inlines.
get_property(auvlos_view_files GLOBAL PROPERTY AUVLOS_VIEW_FILES)
set(auvlos_view_site "${CMAKE_CURRENT_BINARY_DIR}/site/auvlos_view")
set(auvlos_view_copies "")
foreach(file IN LISTS auvlos_view_files)
  get_filename_component(name ${file} NAME)
  if(name STREQUAL "auvview.py")
    set(name "__init__.py")
  endif()
  add_custom_command(OUTPUT "${auvlos_view_site}/${name}"
                     COMMAND ${CMAKE_COMMAND} -E copy ${file} "${auvlos_view_site}/${name}" DEPENDS ${file} VERBATIM)
  list(APPEND auvlos_view_copies "${auvlos_view_site}/${name}")
endforeach()
if(auvlos_view_copies)
  add_custom_target(auvlos_python_view DEPENDS ${auvlos_view_copies})
  add_dependencies(auvlos_python auvlos_python_view)
endif()

# Where `cmake --install` puts the module, relative to the prefix: the interpreter's own
# layout (Debian: lib/python3.X/dist-packages, which /usr/bin/python3 searches under /usr/local).
if(NOT DEFINED AUVLOS_PYTHON_INSTALL_DIR)
  # Debian's default scheme (posix_local) puts packages under <prefix>/local: with the default
  # prefix /usr/local that is lib/python3.X/dist-packages.
  execute_process(
    COMMAND "${Python_EXECUTABLE}" -c
      "import sysconfig as s; g = getattr(s, 'get_default_scheme', lambda: ''); \
p = s.get_path('platlib', vars={'platbase': '', 'base': ''}).lstrip('/'); \
print(p[len('local/'):] if g() == 'posix_local' and p.startswith('local/') else p)"
    OUTPUT_VARIABLE auvlos_py_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(auvlos_py_platlib STREQUAL "")
    set(auvlos_py_platlib "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages")
  endif()
endif()
set(AUVLOS_PYTHON_INSTALL_DIR "${auvlos_py_platlib}" CACHE STRING
    "Install folder of the Python module, relative to CMAKE_INSTALL_PREFIX (or absolute)")
# OPTIONAL: an install after a build of the tools only (cmake/demo.sh) leaves the module out.
install(TARGETS auvlos_python LIBRARY DESTINATION "${AUVLOS_PYTHON_INSTALL_DIR}" COMPONENT python OPTIONAL)
install(FILES auvlos.pyi DESTINATION "${AUVLOS_PYTHON_INSTALL_DIR}" COMPONENT python)
if(auvlos_view_copies)
  install(FILES ${auvlos_view_copies} DESTINATION "${AUVLOS_PYTHON_INSTALL_DIR}/auvlos_view" COMPONENT python)
endif()

