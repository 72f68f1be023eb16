# An installed auvlos with the simulator: COMPONENTS sim must bring auvlos::sim and its
# dependencies (Boost, yaml-cpp) through find_dependency, and a program must link it.
cmake_minimum_required(VERSION 3.16)
project(auvlos_find_sim_consumer LANGUAGES CXX)

find_package(auvlos 0.1 REQUIRED COMPONENTS core sim)
if(NOT TARGET auvlos::sim OR NOT auvlos_sim_FOUND)
  message(FATAL_ERROR "find_package(auvlos COMPONENTS sim) did not define auvlos::sim")
endif()

add_executable(links_sim links_sim.cpp)
target_link_libraries(links_sim PRIVATE auvlos::sim)
