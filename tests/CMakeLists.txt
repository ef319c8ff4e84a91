# Tests that span components or processes (unit tests live next to their
# component, in components/*/test).
add_subdirectory(interop)
add_subdirectory(latency)
add_subdirectory(integration)
add_subdirectory(verification)
add_subdirectory(security)
add_subdirectory(fuzz)
