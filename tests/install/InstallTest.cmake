# ctest: `cmake --install` into a fresh prefix, then run the installed programs
# from an unrelated folder: they must not depend on the source or build tree.
#   cmake -DBUILD_DIR=... -DWORK_DIR=... -P InstallTest.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/elsewhere")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()

set(prefix "${WORK_DIR}/prefix")
foreach(f bin/skeleton bin/skeleton-cli share/skeleton/human.skel share/skeleton/poses/human-kick.pose)
    if(NOT EXISTS "${prefix}/${f}")
        message(FATAL_ERROR "not installed: ${f}")
    endif()
endforeach()

function(run expected_rc)
    execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${WORK_DIR}/elsewhere"
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL expected_rc)
        message(FATAL_ERROR "${ARGN}: exit ${rc}, expected ${expected_rc}\n${out}\n${err}")
    endif()
    message(STATUS "ok: ${ARGN}")
endfunction()

run(0 "${prefix}/bin/skeleton-cli" check)
run(0 "${prefix}/bin/skeleton-cli" check "${prefix}/share/skeleton/quadruped.skel")
run(0 "${prefix}/bin/skeleton-cli" render --pose "${prefix}/share/skeleton/poses/human-kick.pose" -o out.png)
if(NOT EXISTS "${WORK_DIR}/elsewhere/out.png")
    message(FATAL_ERROR "the installed skeleton-cli render wrote no PNG")
endif()
run(0 "${prefix}/bin/skeleton" --help)
