# One folder per app; each folder with a CMakeLists.txt is added.
# The host tools parse their command lines with CLI11 (Debian libcli11-dev, header-only).
if(TARGET auvlos::sim AND AUVLOS_BUILD_APPS)
  find_package(CLI11 2.1 REQUIRED)
endif()
file(GLOB AUVLOS_APP_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS AUVLOS_APP_DIRS)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
