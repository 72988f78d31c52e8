# The ROS 1 nodes over the library (docs/ros.md), built with plain CMake against Debian 12's ROS 1 packages (no catkin
# workspace). Installed as a ROS package: the nodes in lib/ompl_frtree, package.xml and the launch files in
# share/ompl_frtree, so that roslaunch and rosrun find them (share/ompl_frtree/setup.bash for a prefix other than /usr).

# The message packages' CMake configs run catkin and genmsg at configure time, which import catkin_pkg and em with
# PYTHON_EXECUTABLE: Debian's python3, not the python3 first on PATH (a pyenv shim has neither).
if(NOT PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python that catkin runs at configure time")
endif()
set(CATKIN_ENABLE_TESTING OFF CACHE BOOL "catkin's own test targets (the project's tests are its own)")

# What is missing, in <out>; the catkin-based configs are tried only where catkin can run (else they stop CMake).
function(frtree_find_ros out)
    set(missing "")
    find_package(roscpp QUIET)
    if(NOT roscpp_FOUND)
        list(APPEND missing roscpp)
    endif()
    execute_process(COMMAND ${PYTHON_EXECUTABLE} -c "import catkin_pkg, em" RESULT_VARIABLE python_failed
                    OUTPUT_QUIET ERROR_QUIET)
    if(python_failed)
        list(APPEND missing "catkin_pkg and em for ${PYTHON_EXECUTABLE} (-DPYTHON_EXECUTABLE=/usr/bin/python3)")
    endif()
    if(NOT missing)
        foreach(package rosgraph_msgs std_msgs geometry_msgs nav_msgs sensor_msgs tf2_ros tf2_msgs actionlib
                        move_base_msgs visualization_msgs)
            find_package(${package} QUIET)
            if(NOT ${package}_FOUND)
                list(APPEND missing ${package})
            endif()
        endforeach()
    endif()
    set(${out} ${missing} PARENT_SCOPE)
    set(FRTREE_ROS_LIBRARIES ${roscpp_LIBRARIES} ${tf2_ros_LIBRARIES} ${actionlib_LIBRARIES} PARENT_SCOPE)
    set(FRTREE_ROS_INCLUDE_DIRS ${roscpp_INCLUDE_DIRS} ${tf2_ros_INCLUDE_DIRS} ${actionlib_INCLUDE_DIRS}
        ${move_base_msgs_INCLUDE_DIRS} ${visualization_msgs_INCLUDE_DIRS} PARENT_SCOPE)
endfunction()

frtree_find_ros(missing)
if(missing)
    string(REPLACE ";" ", " missing "${missing}")
    if(OMPL_FRTREE_WITH_ROS STREQUAL "AUTO")
        message(STATUS "ompl_frtree: ROS 1 nodes OFF (not found: ${missing}; scripts/install-deps.sh --ros installs "
                       "them)")
        return()
    endif()
    message(FATAL_ERROR "OMPL_FRTREE_WITH_ROS is ON but ROS 1 is not found (${missing}); install it with "
                        "scripts/install-deps.sh --ros or configure with -DOMPL_FRTREE_WITH_ROS=OFF")
endif()
message(STATUS "ompl_frtree: ROS 1 nodes ON")
set_property(GLOBAL PROPERTY FRTREE_WITH_ROS TRUE)

# frtree_ros_node(<name> SOURCES <files> LAYERS <layers>): a ROS node in build/bin, installed where rosrun and
# roslaunch look for the package's executables; its sources may include only the layers it links.
function(frtree_ros_node name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LAYERS" ${ARGN})
    frtree_executable(${name} SOURCES ${ARG_SOURCES} LAYERS ${ARG_LAYERS} LIBS ${FRTREE_ROS_LIBRARIES} CHECK_INCLUDES)
    target_include_directories(${name} SYSTEM PRIVATE ${FRTREE_ROS_INCLUDE_DIRS})
    install(TARGETS ${name} RUNTIME DESTINATION lib/ompl_frtree)
endfunction()

frtree_ros_node(frtree_sim_node SOURCES src/frtree_sim_node.cpp src/SimNode.cpp LAYERS world)
frtree_ros_node(frtree_navigation_node SOURCES src/navigation/frtree_navigation_node.cpp src/navigation/NavigationNode.cpp
                src/navigation/OdometryHistory.cpp src/navigation/RosConversions.cpp
                LAYERS planner)  # its own directory: the sim node may not include its planner headers
# frtree_replay reads bags with librosbag directly: Debian's rosbag CMake config pulls in pluginlib's, which needs
# ROS 2's ament at configure time.
find_library(FRTREE_ROSBAG_LIBRARY rosbag)
find_library(FRTREE_ROSBAG_STORAGE_LIBRARY rosbag_storage)
find_path(FRTREE_ROSBAG_INCLUDE_DIR rosbag/bag.h)
# bag.h includes pluginlib's headers, they class_loader's, rcpputils', rcutils' and ament_index_cpp's, which Debian
# installs one directory down (/usr/include/NAME/NAME).
set(rosbag_include_dirs ${FRTREE_ROSBAG_INCLUDE_DIR})
set(rosbag_found TRUE)
foreach(pair "pluginlib;class_loader.hpp" "class_loader;multi_library_class_loader.hpp" "rcpputils;shared_library.hpp"
             "rcutils;types.h" "ament_index_cpp;get_package_prefix.hpp")
    list(GET pair 0 package)
    list(GET pair 1 header)
    find_path(FRTREE_${package}_INCLUDE_DIR ${package}/${header} PATH_SUFFIXES ${package})
    list(APPEND rosbag_include_dirs ${FRTREE_${package}_INCLUDE_DIR})
    if(NOT FRTREE_${package}_INCLUDE_DIR)
        set(rosbag_found FALSE)
    endif()
endforeach()
if(FRTREE_ROSBAG_LIBRARY AND FRTREE_ROSBAG_STORAGE_LIBRARY AND FRTREE_ROSBAG_INCLUDE_DIR AND rosbag_found)
    frtree_ros_node(frtree_replay SOURCES src/navigation/frtree_replay.cpp src/navigation/OdometryHistory.cpp
                    src/navigation/RosConversions.cpp LAYERS planner)
    target_link_libraries(frtree_replay PRIVATE ${FRTREE_ROSBAG_LIBRARY} ${FRTREE_ROSBAG_STORAGE_LIBRARY})
    target_include_directories(frtree_replay SYSTEM PRIVATE ${rosbag_include_dirs})
    set_property(GLOBAL PROPERTY FRTREE_WITH_REPLAY TRUE)
else()
    message(STATUS "ompl_frtree: frtree_replay OFF (librosbag not found; scripts/install-deps.sh --ros installs it)")
endif()

set(share ${CMAKE_INSTALL_DATADIR}/ompl_frtree)
install(FILES package.xml setup.bash DESTINATION ${share})
install(DIRECTORY launch rviz DESTINATION ${share})
# roslaunch finds a package's executables under PREFIX/lib/<package> for /usr and for every CMAKE_PREFIX_PATH entry
# holding a .catkin marker (catkin's find_in_workspaces): the marker makes any other prefix one of them.
if(NOT CMAKE_INSTALL_PREFIX STREQUAL "/usr")
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/catkin_marker "")
    install(FILES ${CMAKE_CURRENT_BINARY_DIR}/catkin_marker DESTINATION . RENAME .catkin)
endif()
