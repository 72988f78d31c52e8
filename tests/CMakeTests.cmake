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
