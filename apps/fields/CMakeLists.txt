# auvfields: sample the library's potential and vector fields on grids (CSV) for the seed's
# field figures (Fig. 1-4); apps/fields/plot_fields.py draws them.
if(NOT AUVLOS_BUILD_APPS)
  return()
endif()
add_executable(auvfields main.cpp)
target_link_libraries(auvfields PRIVATE auvlos::core)
auvlos_set_warnings(auvfields)
