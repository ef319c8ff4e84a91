# Tests that span components or processes (unit tests live next to their
# component, in components/*/test).
add_subdirectory(interop)
add_subdirectory(latency)
add_subdirectory(integration)
add_subdirectory(verification)
add_subdirectory(security)
add_subdirectory(fuzz)

# The suite's scheduling rules (timeouts, RUN_SERIAL for whole-system tests).
add_test(NAME suite_test_properties COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/suite/check-test-properties.sh ${CMAKE_BINARY_DIR})
set_tests_properties(suite_test_properties PROPERTIES LABELS unit TIMEOUT 60)
