find_package(GTest REQUIRED)
include(GoogleTest)

# Every tests/<layer>/<Name>Test.cpp is one executable, linked with that layer and those below it, plus the world
# (the ground truth every test may check against). Each TEST case is its own CTest entry.
get_property(all_layers GLOBAL PROPERTY FRTREE_LAYER_TARGETS)
get_property(frtree_layer_names GLOBAL PROPERTY FRTREE_LAYER_NAMES)  # those configured (render is optional)
foreach(layer ${frtree_layer_names})
    file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*Test.cpp)
    foreach(source ${test_sources})
        get_filename_component(name ${source} NAME_WE)
        set(target test_${name})
        add_executable(${target} ${source})
        target_compile_options(${target} PRIVATE ${FRTREE_WARNINGS})
        target_compile_definitions(${target} PRIVATE
            FRTREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FRTREE_BINARY_DIR="${PROJECT_BINARY_DIR}")
        if(OMPL_FRTREE_WITH_RENDER)
            target_compile_definitions(${target} PRIVATE FRTREE_WITH_RENDER)
        endif()
        frtree_link_layers(${target} ${layer} world)
        target_link_libraries(${target} PRIVATE GTest::gtest GTest::gtest_main fcl)
        gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} NO_PRETTY_VALUES
                             PROPERTIES TIMEOUT 600)
    endforeach()
endforeach()

# Tests that run the command-line programs need them built first.
foreach(pair "test_GeneratorTest;frtree_generate" "test_GeneratorTest;frtree_scenario_info" "test_NavigateTest;frtree_navigate"
             "test_NavigateTest;frtree_import_world")
    list(GET pair 0 test_target)
    list(GET pair 1 program)
    if(TARGET ${test_target} AND TARGET ${program})
        add_dependencies(${test_target} ${program})
    endif()
endforeach()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/CMakeTests.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/CMakeTests.cmake)
endif()

# Labels of discovered cases (README, "Tests"): read by ctest after every executable's discovered cases.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/Labels.cmake)
