# Tests that are not GoogleTest cases.
add_test(NAME Package.OutsideProjectBuildsAndRuns
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${PROJECT_BINARY_DIR}/outside_project -DWITH_RENDER=${OMPL_FRTREE_WITH_RENDER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/package/OutsideProject.cmake)
# Label package: it installs the library and builds an outside project against it without sanitizers, so the
# sanitizer pass (which builds only the tests and the programs they run) leaves it out.
set_tests_properties(Package.OutsideProjectBuildsAndRuns PROPERTIES TIMEOUT 600 LABELS package)

# The API docs build without a single doxygen warning (skipped where doxygen is not installed).
find_program(FRTREE_DOXYGEN doxygen)
add_test(NAME Docs.DoxygenHasNoWarnings
         COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${FRTREE_DOXYGEN} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${PROJECT_BINARY_DIR}/doxygen_check -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/DoxygenNoWarnings.cmake)
# Label docs: no compiled code of ours runs in it, so the sanitizer pass leaves it out.
set_tests_properties(Docs.DoxygenHasNoWarnings PROPERTIES TIMEOUT 120 SKIP_REGULAR_EXPRESSION "SKIPPED: doxygen"
                                                          LABELS docs)

# Benchmark.*: frtree_benchmark end to end (the test runs the program, so it must be built first).
if(TARGET test_BenchmarkTest AND TARGET frtree_benchmark)
    add_dependencies(test_BenchmarkTest frtree_benchmark)
endif()

# RosSim.*: frtree_sim_node end to end through ROS (tests/ros/run_sim_test.sh: its own roscore on a free port,
# roslaunch from an install of this build), where the ROS 1 nodes are built. Labels: ros; package, as it installs
# the build (which the sanitizer pass does not link).
get_property(frtree_with_ros GLOBAL PROPERTY FRTREE_WITH_ROS)
if(frtree_with_ros)
    add_test(NAME RosSim.DrivesAndReportsCollision
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ros/run_sim_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
    set_tests_properties(RosSim.DrivesAndReportsCollision PROPERTIES TIMEOUT 300 LABELS "ros;package"
                                                                     RESOURCE_LOCK ros_real_time)
endif()

# RosNavigation.*: frtree_navigation_node driving frtree_sim_node through the move_base action
# (tests/ros/run_navigation_test.sh), one case per scenario; the Jackal forest has a 270 degree lidar mounted off the
# robot's centre. Labels as RosSim.*. These run against the wall clock (the simulator paces itself by it), so they
# hold the lock ros_real_time and run one at a time (in a -j2 run another test may run beside one).
if(frtree_with_ros)
    foreach(case "ForestSucceedsAndCancelStops;forest_sparse" "MazeSucceedsAndCancelStops;maze"
                 "Jackal270DegreeOffsetScanSucceedsAndCancelStops;jackal_forest")
        list(GET case 0 name)
        list(GET case 1 scenario)
        add_test(NAME RosNavigation.${name}
                 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ros/run_navigation_test.sh ${PROJECT_BINARY_DIR}
                         ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/scenarios/${scenario}.yaml ${scenario})
        set_tests_properties(RosNavigation.${name} PROPERTIES TIMEOUT 300 LABELS "ros;package"
                                                                    RESOURCE_LOCK ros_real_time)
    endforeach()
endif()

# ForestSweep.*: benchmarks/forest_sweep.py's tables from a fixture of runs (--summary-only; Python 3 only). Label
# docs: no compiled code of ours runs in it, so the sanitizer pass leaves it out.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
    add_test(NAME ForestSweep.PairedTableComparesModesOnTheWorldsBothReach
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/forest_sweep_paired_test.py
                     ${PROJECT_SOURCE_DIR}/benchmarks/forest_sweep.py)
    set_tests_properties(ForestSweep.PairedTableComparesModesOnTheWorldsBothReach PROPERTIES TIMEOUT 60 LABELS docs)
endif()
