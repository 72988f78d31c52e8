# A user's project: finds the installed ompl_frtree package and links its exported targets, nothing else.
# outside_app links the core ompl_frtree::ompl_frtree only (OutsideProject.cmake checks it needs no Cairo);
# outside_baselines the baselines component; outside_render, with -DEXPECT_RENDER=ON, the render component. With
# -DEXPECT_RENDER=OFF, asking for the render component must fail.
cmake_minimum_required(VERSION 3.16)
project(frtree_outside_project LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
option(EXPECT_RENDER "the installed package has the render component" ON)
find_package(ompl_frtree REQUIRED COMPONENTS baselines)
add_executable(outside_app main.cpp)
target_link_libraries(outside_app ompl_frtree::ompl_frtree)
add_executable(outside_baselines baselines.cpp)
target_link_libraries(outside_baselines ompl_frtree::baselines)
if(EXPECT_RENDER)
    find_package(ompl_frtree REQUIRED COMPONENTS render)
    add_executable(outside_render render.cpp)
    target_link_libraries(outside_render ompl_frtree::render)
else()
    find_package(ompl_frtree QUIET COMPONENTS render)
    if(ompl_frtree_FOUND OR TARGET ompl_frtree::render)
        message(FATAL_ERROR "find_package(ompl_frtree COMPONENTS render) succeeded on a package built without it")
    endif()
endif()
