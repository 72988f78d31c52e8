# Tests that are not GoogleTest cases.
add_test(NAME Package.OutsideProjectBuildsAndRuns
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${PROJECT_BINARY_DIR}/outside_project -P ${CMAKE_CURRENT_SOURCE_DIR}/package/OutsideProject.cmake)
set_tests_properties(Package.OutsideProjectBuildsAndRuns PROPERTIES TIMEOUT 600)
