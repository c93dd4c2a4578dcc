# glint_add_snapshot_tests(CASES FILE) in a project of its own: a small UI and a cases file of two cases (and a
# comment) in a fresh folder, goldens made by glint test --update; the project registers exactly the two cases, each
# passes under ctest, and one whose golden is gone fails saying to run --update. Arguments: SOURCE_DIR, WORK_DIR,
# GLINT.
cmake_minimum_required(VERSION 3.25)
function(run_step description)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE errors)
  set(step_output "${output}${errors}" PARENT_SCOPE)
  message(STATUS "${description}:\n${output}${errors}")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${description} failed (${status}): ${ARGN}")
  endif()
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/ui")
file(WRITE "${WORK_DIR}/ui/button.xml" [[<ui width="96" height="54" background="#1b1e23">
  <lighting source="default"/>
  <column width="fill" height="fill" align="center" padding="12">
    <button id="play" material="chrome" width="60" height="24" corner-radius="8"/>
  </column>
</ui>
]])
file(WRITE "${WORK_DIR}/ui/cases.txt" [[# NAME | UI FILE | ENVIRONMENT | ORIENTATION | ACTIONS
button         | button.xml | default | 0,0,0 | -
button.hovered | button.xml | default | 0,0,0 | hover:play
]])
file(WRITE "${WORK_DIR}/CMakeLists.txt" "cmake_minimum_required(VERSION 3.25)
project(SnapshotTestsOfAnApplication NONE)
enable_testing()
set(GLINT_PROGRAM \"${GLINT}\")
include(\"${SOURCE_DIR}/cmake/GlintSnapshotTests.cmake\")
glint_add_snapshot_tests(CASES ui/cases.txt)
")
run_step("goldens" "${GLINT}" test "${WORK_DIR}/ui/cases.txt" --update --output "${WORK_DIR}/report")
run_step("configure" "${CMAKE_COMMAND}" -S "${WORK_DIR}" -B "${WORK_DIR}/build")
run_step("list" "${CMAKE_CTEST_COMMAND}" --test-dir "${WORK_DIR}/build" -N)
if(NOT step_output MATCHES "Test #1: button\n.*Test #2: button.hovered\n.*Total Tests: 2\n")
  message(FATAL_ERROR "the project did not register exactly the cases button and button.hovered")
endif()
run_step("run" "${CMAKE_CTEST_COMMAND}" --test-dir "${WORK_DIR}/build" -L snapshot --output-on-failure)
file(REMOVE "${WORK_DIR}/ui/goldens/button.hovered.png")
execute_process(COMMAND "${CMAKE_CTEST_COMMAND}" --test-dir "${WORK_DIR}/build" --output-on-failure
                RESULT_VARIABLE status OUTPUT_VARIABLE output)
message(STATUS "without a golden:\n${output}")
if(status EQUAL 0 OR NOT output MATCHES "FAIL    button.hovered: no golden [^\n]*; run with --update to make it"
   OR NOT output MATCHES "1 tests failed out of 2")
  message(FATAL_ERROR "the case without a golden did not fail as glint test reports it")
endif()
