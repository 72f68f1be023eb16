# One folder per app; each folder with a CMakeLists.txt is added.
file(GLOB AUVLOS_APP_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS AUVLOS_APP_DIRS)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
