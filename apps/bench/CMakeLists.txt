# auvbench: Google Benchmark figures of the core updates, the plant and whole missions
# (docs/benchmarks.md). Built with the project's default flags; nothing here adds -O3/-march.
if(NOT AUVLOS_BUILD_BENCHMARKS)
  return()
endif()
if(NOT TARGET auvlos::sim)
  return()
endif()
find_package(benchmark REQUIRED)
add_executable(auvbench main.cpp alloc_counter.cpp)
target_link_libraries(auvbench PRIVATE auvlos::sim benchmark::benchmark)
target_compile_definitions(auvbench PRIVATE AUVBENCH_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
auvlos_set_warnings(auvbench)
