cmake_minimum_required(VERSION 3.16)
project(ompl_frtree VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "FRTree: navigation in unknown cluttered environments with a tree of free regions, for OMPL")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(FRTREE_WARNINGS -Wall -Wextra)

option(FRTREE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FRTREE_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(FRTREE_BUILD_FUZZERS "Build the libFuzzer targets of fuzz/ (clang only; see scripts/run-fuzz.sh)" OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ompl 1.5 REQUIRED)
include(cmake/FindOmplTarget.cmake)
find_package(fcl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(CAIRO IMPORTED_TARGET cairo)
# The render component (ompl_frtree::render: the PNG / SVG pictures of a run) is the only user of Cairo; without it
# the library, the tools, the benchmarks and every other test build, and frtree_navigate refuses --png, --svg and
# --frames with a message that says so.
option(OMPL_FRTREE_WITH_RENDER "Build the render component (needs Cairo)" ${CAIRO_FOUND})
if(OMPL_FRTREE_WITH_RENDER AND NOT CAIRO_FOUND)
    message(FATAL_ERROR "OMPL_FRTREE_WITH_RENDER is ON but Cairo (pkg-config cairo, Debian libcairo2-dev) was not "
                        "found; install it or configure with -DOMPL_FRTREE_WITH_RENDER=OFF")
endif()
message(STATUS "ompl_frtree: render component ${OMPL_FRTREE_WITH_RENDER}")

include(cmake/FrtreeModules.cmake)

# The layers, bottom up; each uses only those it names (and what they use).
frtree_layer(geometry PUBLIC Eigen3::Eigen)
frtree_layer(world DEPENDS geometry PRIVATE fcl yaml-cpp tinyxml2::tinyxml2)
frtree_layer(perception DEPENDS geometry)
frtree_layer(decomposition DEPENDS geometry)
frtree_layer(tree DEPENDS perception decomposition)
frtree_layer(adapter DEPENDS geometry PUBLIC ompl_frtree::ompl)
frtree_layer(optimization DEPENDS adapter decomposition world PUBLIC ompl_frtree::ompl PRIVATE PkgConfig::IPOPT)
frtree_layer(planner DEPENDS tree optimization world PUBLIC ompl_frtree::ompl)
frtree_layer(baselines DEPENDS planner world PUBLIC ompl_frtree::ompl LIBRARY ompl_frtree_baselines)
if(OMPL_FRTREE_WITH_RENDER)
    frtree_layer(render DEPENDS planner PRIVATE PkgConfig::CAIRO LIBRARY ompl_frtree_render)
endif()

# The installed libraries. ompl_frtree::ompl_frtree: the FRTree planner and every layer it is built of;
# ompl_frtree::baselines (component baselines): the receding-horizon baselines and the known-map checkers of the
# benchmarks, on top of it (the core never uses them: the include check of frtree_layer and --no-undefined both
# fail otherwise); ompl_frtree::render (component render, with OMPL_FRTREE_WITH_RENDER): the pictures.
frtree_library(ompl_frtree EXPORT_NAME ompl_frtree EXPORT ompl_frtreeTargets)
frtree_library(ompl_frtree_baselines EXPORT_NAME baselines EXPORT ompl_frtree_baselinesTargets DEPENDS ompl_frtree)
if(OMPL_FRTREE_WITH_RENDER)
    frtree_library(ompl_frtree_render EXPORT_NAME render EXPORT ompl_frtree_renderTargets DEPENDS ompl_frtree)
    install(DIRECTORY include/ompl_frtree DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
else()
    install(DIRECTORY include/ompl_frtree DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN render EXCLUDE)
endif()
set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_frtree)
configure_package_config_file(cmake/ompl_frtreeConfig.cmake.in
    ${PROJECT_BINARY_DIR}/ompl_frtreeConfig.cmake INSTALL_DESTINATION ${config_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ompl_frtreeConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ompl_frtreeConfig.cmake ${PROJECT_BINARY_DIR}/ompl_frtreeConfigVersion.cmake
              cmake/FindOmplTarget.cmake DESTINATION ${config_dir})
install(DIRECTORY scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_frtree)

# Programs, each in build/bin.
foreach(dir tools demos)
    if(EXISTS ${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()

# The ROS 1 nodes (ros/, docs/ros.md) on top of the library. AUTO (the default) builds them where Debian's ROS 1
# packages are found (scripts/install-deps.sh --ros) and says so either way; a machine without ROS configures and
# builds exactly as without them.
set(OMPL_FRTREE_WITH_ROS AUTO CACHE STRING "Build the ROS 1 nodes of ros/: AUTO (where ROS 1 is found), ON or OFF")
set_property(CACHE OMPL_FRTREE_WITH_ROS PROPERTY STRINGS AUTO ON OFF)
if(OMPL_FRTREE_WITH_ROS STREQUAL "AUTO" OR OMPL_FRTREE_WITH_ROS)
    add_subdirectory(ros)
else()
    message(STATUS "ompl_frtree: ROS 1 nodes OFF (OMPL_FRTREE_WITH_ROS=${OMPL_FRTREE_WITH_ROS})")
endif()

if(FRTREE_BUILD_BENCHMARKS AND EXISTS ${PROJECT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
    add_subdirectory(benchmarks)
endif()

if(FRTREE_BUILD_FUZZERS)
    add_subdirectory(fuzz)
endif()

if(FRTREE_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
