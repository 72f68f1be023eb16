cmake_minimum_required(VERSION 3.16)
project(follow_line LANGUAGES CXX)

find_package(auvlos 0.1 REQUIRED COMPONENTS core)

add_executable(follow_line follow_line.cpp)
target_link_libraries(follow_line PRIVATE auvlos::core)
