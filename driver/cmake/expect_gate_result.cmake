# cmake -DEXPECTED=N "-DCOMMAND=prog;arg;..." -DJUNIT=FILE -DPLUGIN=NAME
#       "-DMUST_FAIL=check;check;..." "-DMUST_PASS=check;check;..." -P expect_gate_result.cmake
# Runs COMMAND (a `wallbench compare ... --baseline B --junit FILE`), then requires
#   - exit code exactly EXPECTED (WILL_FAIL would accept any failure, including exit 2 for bad input);
#   - MUST_FAIL: at least one of these checks of PLUGIN has a <failure> in the JUnit file (the gate
#     bit for the reason the test is about);
#   - MUST_PASS: none of these checks of PLUGIN failed, and at least one of them is in the file (the
#     gate did not bite for another reason, e.g. a penetration check when the defect is energy).
# Every failing check's message is printed, so the ctest log says what the gate saw.
if(NOT DEFINED EXPECTED OR NOT DEFINED COMMAND OR NOT DEFINED JUNIT OR NOT DEFINED PLUGIN)
  message(FATAL_ERROR "expect_gate_result.cmake needs EXPECTED, COMMAND, JUNIT and PLUGIN")
endif()
file(REMOVE "${JUNIT}")
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE code)
if(NOT "${code}" STREQUAL "${EXPECTED}")
  message(FATAL_ERROR "expected exit code ${EXPECTED}, got ${code}: ${COMMAND}")
endif()
message(STATUS "exit code ${code} as expected")
if(NOT EXISTS "${JUNIT}")
  message(FATAL_ERROR "no JUnit file ${JUNIT} was written")
endif()
file(READ "${JUNIT}" xml)
# For CMake lists and the log: no ';' (it would split a list), no XML entities in the messages.
string(REPLACE "&lt;" "<" xml "${xml}")
string(REPLACE "&gt;" ">" xml "${xml}")
string(REPLACE "&quot;" "'" xml "${xml}")
string(REPLACE "&amp;" "&" xml "${xml}")
string(REPLACE ";" "," xml "${xml}")

# The outcome of one check of PLUGIN: "failure", "system-out" (passed), "skipped", or "" (absent).
function(check_outcome check out_var msg_var)
  set(${out_var} "" PARENT_SCOPE)
  set(${msg_var} "" PARENT_SCOPE)
  string(REGEX MATCH "<testcase classname=\"[^\"]*\\.${PLUGIN}\" name=\"${check}\"[^>]*>[ \r\n]*<([a-z-]+)( message=\"([^\"]*)\")?"
         m "${xml}")
  if(m)
    set(${out_var} "${CMAKE_MATCH_1}" PARENT_SCOPE)
    set(${msg_var} "${CMAKE_MATCH_3}" PARENT_SCOPE)
  endif()
endfunction()

# Print every failure of the file (any plugin), for the log.
string(REGEX MATCHALL "name=\"[^\"]*\" time=\"[^\"]*\">[ \r\n]*<failure message=\"[^\"]*\"" failures "${xml}")
foreach(f IN LISTS failures)
  string(REGEX REPLACE "name=\"([^\"]*)\".*<failure message=\"([^\"]*)\"" "\\1: \\2" line "${f}")
  message(STATUS "gate failure: ${line}")
endforeach()

if(MUST_FAIL)
  set(bitten "")
  foreach(check IN LISTS MUST_FAIL)
    check_outcome(${check} outcome msg)
    if(outcome STREQUAL "failure")
      list(APPEND bitten ${check})
    endif()
  endforeach()
  if(NOT bitten)
    message(FATAL_ERROR "the gate exited ${code} but none of the expected checks of ${PLUGIN} failed: ${MUST_FAIL} "
                        "(it failed for another reason, see the gate failures above)")
  endif()
  message(STATUS "failed as expected: ${PLUGIN} ${bitten}")
endif()

if(MUST_PASS)
  set(present 0)
  foreach(check IN LISTS MUST_PASS)
    check_outcome(${check} outcome msg)
    if(outcome STREQUAL "failure")
      message(FATAL_ERROR "check ${check} of ${PLUGIN} failed, but this test's defect should not affect it: ${msg}")
    endif()
    if(outcome STREQUAL "system-out")
      math(EXPR present "${present} + 1")
    endif()
  endforeach()
  if(present EQUAL 0)
    message(FATAL_ERROR "none of the checks ${MUST_PASS} of ${PLUGIN} is in ${JUNIT}: the baseline does not gate them")
  endif()
  message(STATUS "passed as expected: ${present} of ${MUST_PASS}")
endif()
