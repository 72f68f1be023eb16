# auvfields: sample the library's potential and vector fields on grids (CSV) for the seed's
# field figures (Fig. 1-4); apps/fields/plot_fields.py draws them.
if(NOT AUVLOS_BUILD_APPS OR NOT TARGET auvlos::sim)
  return()
endif()
add_executable(auvfields main.cpp)
find_package(CLI11 2.1 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
target_link_libraries(auvfields PRIVATE auvlos::sim CLI11::CLI11 nlohmann_json::nlohmann_json)
auvlos_set_warnings(auvfields)
auvlos_tool(auvfields SCRIPTS plot_fields.py)
