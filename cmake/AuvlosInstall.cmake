# Install rules and the CMake package files, so that a user project can say
#   find_package(auvlos 0.1 REQUIRED)             # core, and sim when it was installed
#   find_package(auvlos 0.1 REQUIRED COMPONENTS core sim)
#   target_link_libraries(app PRIVATE auvlos::core)
# Two export sets: the header-only core (needs Eigen only) and the simulator library
# (needs Boost and yaml-cpp as well), so a firmware or core-only user never pulls in the
# simulator's dependencies.
include(CMakePackageConfigHelpers)

set(AUVLOS_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/auvlos"
    CACHE STRING "Where auvlosConfig.cmake is installed, relative to the prefix")
mark_as_advanced(AUVLOS_INSTALL_CMAKEDIR)

# --- core: the public headers (all but the simulator's) ------------------------------------
# and the C API library auvlos::c with its header auvlos/auvlos.h.
install(TARGETS auvlos_core auvlos_c EXPORT auvlosCoreTargets
        ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT auvlos_core)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/auvlos"
        DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
        COMPONENT auvlos_core
        FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h"
        PATTERN "sim" EXCLUDE)
install(EXPORT auvlosCoreTargets
        NAMESPACE auvlos::
        DESTINATION "${AUVLOS_INSTALL_CMAKEDIR}"
        COMPONENT auvlos_core)

# --- sim: the simulator library and its headers, when it is built ----------------------------
set(AUVLOS_CONFIG_HAS_SIM OFF)
if(TARGET auvlos_sim)
  set(AUVLOS_CONFIG_HAS_SIM ON)
  install(TARGETS auvlos_sim EXPORT auvlosSimTargets
          ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT auvlos_sim
          LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT auvlos_sim)
  if(IS_DIRECTORY "${PROJECT_SOURCE_DIR}/include/auvlos/sim")
    install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/auvlos/sim"
            DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/auvlos"
            COMPONENT auvlos_sim
            FILES_MATCHING PATTERN "*.hpp")
  endif()
  install(EXPORT auvlosSimTargets
          NAMESPACE auvlos::
          DESTINATION "${AUVLOS_INSTALL_CMAKEDIR}"
          COMPONENT auvlos_sim)
endif()

# --- tools: auvsim, auvcampaign, auvreplay, auvfields (and auvview, apps/view) in bin/, their --
# plot scripts and the page's files in share/auvlos/, where an installed tool looks for them
# (apps/common/plot_script.hpp).
get_property(auvlos_tools GLOBAL PROPERTY AUVLOS_TOOLS)
get_property(auvlos_tool_scripts GLOBAL PROPERTY AUVLOS_TOOL_SCRIPTS)
if(auvlos_tools)
  install(TARGETS ${auvlos_tools} RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT auvlos_tools)
  list(REMOVE_DUPLICATES auvlos_tool_scripts)  # the page's files are beside more than one tool
  set(auvlos_tool_data ${auvlos_tool_scripts})
  list(FILTER auvlos_tool_scripts INCLUDE REGEX "[.]py$")
  list(FILTER auvlos_tool_data EXCLUDE REGEX "[.]py$")
  install(PROGRAMS ${auvlos_tool_scripts} DESTINATION "${CMAKE_INSTALL_DATADIR}/auvlos" COMPONENT auvlos_tools)
  install(FILES ${auvlos_tool_data} DESTINATION "${CMAKE_INSTALL_DATADIR}/auvlos" COMPONENT auvlos_tools)
endif()

# --- package files ---------------------------------------------------------------------------
configure_package_config_file(
  "${PROJECT_SOURCE_DIR}/cmake/auvlosConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/auvlosConfig.cmake"
  INSTALL_DESTINATION "${AUVLOS_INSTALL_CMAKEDIR}")
# The install holds static libraries (auvlos::c, and auvlos::sim when built), so it is
# specific to its architecture.
set(auvlos_arch_independent "")
write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/auvlosConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMajorVersion
  ${auvlos_arch_independent})
install(FILES "${PROJECT_BINARY_DIR}/auvlosConfig.cmake"
              "${PROJECT_BINARY_DIR}/auvlosConfigVersion.cmake"
        DESTINATION "${AUVLOS_INSTALL_CMAKEDIR}"
        COMPONENT auvlos_core)
