# Installs ompl_frtree into a fresh prefix, then configures, builds and runs an outside project against it: the core
# library (which must need no Cairo: its program's shared-library dependencies are checked), the baselines component
# and, when the build has it, the render component (otherwise asking for it must fail).
# Invoked as: cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DWITH_RENDER=ON|OFF -P OutsideProject.cmake
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
# Each step is one command, its arguments separated by |.
set(steps
    "${CMAKE_COMMAND}|--install|${BUILD_DIR}|--prefix|${WORK_DIR}/prefix"
    "${CMAKE_COMMAND}|-S|${SOURCE_DIR}/tests/package/outside_project|-B|${WORK_DIR}/build|-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix|-DCMAKE_BUILD_TYPE=Release|-DEXPECT_RENDER=${WITH_RENDER}"
    "${CMAKE_COMMAND}|--build|${WORK_DIR}/build"
    "${WORK_DIR}/build/outside_app"
    "${WORK_DIR}/build/outside_baselines")
if(WITH_RENDER)
    list(APPEND steps "${WORK_DIR}/build/outside_render")
endif()
foreach(step ${steps})
    string(REPLACE "|" ";" command "${step}")
    string(REPLACE "|" " " shown "${step}")
    execute_process(COMMAND ${command} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                    WORKING_DIRECTORY ${WORK_DIR})
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "step failed (${rc}): ${shown}\n${out}\n${err}")
    endif()
endforeach()
find_program(LDD ldd)
if(LDD)
    execute_process(COMMAND ${LDD} ${WORK_DIR}/build/outside_app OUTPUT_VARIABLE libs RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0 OR NOT libs MATCHES "libompl_frtree\\.so")
        message(FATAL_ERROR "ldd outside_app failed or does not list libompl_frtree.so:\n${libs}")
    endif()
    if(libs MATCHES "libcairo")
        message(FATAL_ERROR "outside_app links only ompl_frtree::ompl_frtree, yet needs Cairo:\n${libs}")
    endif()
endif()
message(STATUS "outside project built and ran against the installed package (render: ${WITH_RENDER})")
