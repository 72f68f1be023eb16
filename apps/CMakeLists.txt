# One folder per app; each folder with a CMakeLists.txt is added.
# The host tools parse their command lines with CLI11 (Debian libcli11-dev, header-only).
if(TARGET auvlos::sim AND AUVLOS_BUILD_APPS)
  find_package(CLI11 2.1 REQUIRED)
endif()
# auvlos_tool(TARGET [SCRIPTS file...]): a user-facing tool, installed into bin/ (see
# cmake/AuvlosInstall.cmake) with its scripts and their companion files in share/auvlos/. The
# build copies them beside the tool, so the tool finds them relative to itself in both trees
# (apps/common/plot_script.hpp). A file is relative to the tool's folder, or absolute.
# The copies are brought up to date whenever the tool is built, also when only a script changed.
function(auvlos_tool target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SCRIPTS")
  set_property(GLOBAL APPEND PROPERTY AUVLOS_TOOLS ${target})
  set(copies "")
  foreach(script IN LISTS arg_SCRIPTS)
    if(IS_ABSOLUTE ${script})
      set(src ${script})
    else()
      set(src ${CMAKE_CURRENT_SOURCE_DIR}/${script})
    endif()
    get_filename_component(name ${src} NAME)
    set(copy ${CMAKE_CURRENT_BINARY_DIR}/${name})  # the tool's own folder (no RUNTIME_OUTPUT_DIRECTORY)
    add_custom_command(OUTPUT ${copy} COMMAND ${CMAKE_COMMAND} -E copy ${src} ${copy} DEPENDS ${src} VERBATIM)
    list(APPEND copies ${copy})
    set_property(GLOBAL APPEND PROPERTY AUVLOS_TOOL_SCRIPTS ${src})
  endforeach()
  if(copies)
    add_custom_target(${target}_scripts DEPENDS ${copies})
    add_dependencies(${target} ${target}_scripts)
  endif()
endfunction()

# What only the host tools share (apps/common): their exit codes, the guarded main, the
# command-line handling and starting the plot scripts. Not part of the simulator library, and
# not installed: a program using auvlos::sim has its own main.
if(TARGET auvlos::sim AND AUVLOS_BUILD_APPS)
  add_library(auvlos_tool_common STATIC common/spawn.cpp)
  target_link_libraries(auvlos_tool_common PUBLIC auvlos::sim)
  auvlos_set_warnings(auvlos_tool_common)
endif()

# What reads a run folder (plot_run.py and the page both do), and the page generator with the
# style and scripts it inlines (apps/view/, docs/figures.md): beside every tool that runs them.
set(AUVLOS_RUN_FILES ${CMAKE_CURRENT_SOURCE_DIR}/common/run_files.py)
set(AUVLOS_VIEW_FILES
    ${CMAKE_CURRENT_SOURCE_DIR}/view/auvview.py
    ${CMAKE_CURRENT_SOURCE_DIR}/view/auvview.css
    ${CMAKE_CURRENT_SOURCE_DIR}/view/auvview_common.js
    ${CMAKE_CURRENT_SOURCE_DIR}/view/auvview_run.js
    ${CMAKE_CURRENT_SOURCE_DIR}/view/auvview_campaign.js
    ${AUVLOS_RUN_FILES})
set_property(GLOBAL PROPERTY AUVLOS_VIEW_FILES ${AUVLOS_VIEW_FILES})  # also the Python module's (python/)

file(GLOB AUVLOS_APP_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS AUVLOS_APP_DIRS)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
