# A user's project: finds the installed ompl_frtree package and links its exported target, nothing else.
cmake_minimum_required(VERSION 3.16)
project(frtree_outside_project LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ompl_frtree REQUIRED)
add_executable(outside_app main.cpp)
target_link_libraries(outside_app ompl_frtree::ompl_frtree)
