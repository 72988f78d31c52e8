# Builds the API docs from docs/Doxyfile into WORK_DIR and fails if doxygen reports any warning.
# Invoked as: cmake -DSOURCE_DIR=... -DWORK_DIR=... [-DDOXYGEN=...] -P DoxygenNoWarnings.cmake
# Without doxygen the test prints "SKIPPED" (the test's SKIP_REGULAR_EXPRESSION) and passes as skipped.
if(NOT DOXYGEN)
    find_program(DOXYGEN doxygen)
endif()
if(NOT DOXYGEN)
    message(STATUS "SKIPPED: doxygen is not installed (scripts/install-deps.sh installs it)")
    return()
endif()
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
# The committed configuration, with the output and the warning log redirected into the build tree.
file(READ ${SOURCE_DIR}/docs/Doxyfile config)
string(APPEND config "\nOUTPUT_DIRECTORY = \"${WORK_DIR}\"\nWARN_LOGFILE = \"${WORK_DIR}/warnings.log\"\n")
file(WRITE ${WORK_DIR}/Doxyfile "${config}")
execute_process(COMMAND ${DOXYGEN} ${WORK_DIR}/Doxyfile WORKING_DIRECTORY ${SOURCE_DIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "doxygen failed (${rc}):\n${out}\n${err}")
endif()
file(READ ${WORK_DIR}/warnings.log warnings)
if(NOT warnings STREQUAL "")
    message(FATAL_ERROR "doxygen docs/Doxyfile reported warnings:\n${warnings}")
endif()
message(STATUS "doxygen docs/Doxyfile: no warning")
