# One folder per app; each folder with a CMakeLists.txt is added.
# The host tools parse their command lines with CLI11 (Debian libcli11-dev, header-only).
if(TARGET auvlos::sim AND AUVLOS_BUILD_APPS)
  find_package(CLI11 2.1 REQUIRED)
endif()
# auvlos_tool(TARGET [SCRIPTS script.py...]): a user-facing tool, installed into bin/ (see
# cmake/AuvlosInstall.cmake) with its plot scripts in share/auvlos/. The build copies the
# scripts beside the tool, so the tool finds them relative to itself in both trees
# (apps/common/plot_script.hpp).
function(auvlos_tool target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SCRIPTS")
  set_property(GLOBAL APPEND PROPERTY AUVLOS_TOOLS ${target})
  foreach(script IN LISTS arg_SCRIPTS)
    set(src ${CMAKE_CURRENT_SOURCE_DIR}/${script})
    add_custom_command(TARGET ${target} POST_BUILD
                       COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} $<TARGET_FILE_DIR:${target}>/${script}
                       VERBATIM)
    set_property(GLOBAL APPEND PROPERTY AUVLOS_TOOL_SCRIPTS ${src})
  endforeach()
endfunction()

# What only the host tools share (apps/common): their exit codes, the guarded main, the
# command-line handling and starting the plot scripts. Not part of the simulator library, and
# not installed: a program using auvlos::sim has its own main.
if(TARGET auvlos::sim AND AUVLOS_BUILD_APPS)
  add_library(auvlos_tool_common STATIC common/spawn.cpp)
  target_link_libraries(auvlos_tool_common PUBLIC auvlos::sim)
  auvlos_set_warnings(auvlos_tool_common)
endif()

file(GLOB AUVLOS_APP_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS AUVLOS_APP_DIRS)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
