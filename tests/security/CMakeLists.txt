# DDS Security (docs/security.md): the refusals of the participant checks,
# the secure handshake and permissions on every stack pair (label security),
# and the outsider test on the whole flight system (label integration).
# SECURED: these make their own identities in /tmp, once per test process.
mvip_add_test(NAME mvip_security_tests SOURCES security_refusal_test.cpp secure_bus_test.cpp
              LIBS mvip_pki mvip_bus OpenSSL::Crypto LABELS "security;interop" TIMEOUT 90 SECURED)
target_include_directories(mvip_security_tests PRIVATE ${PROJECT_SOURCE_DIR}/deployment/pki/src)
# The junk commands of the flood test and of the flood benchmark's load
# (mvip-command-flood, tests/security/run-command-flood.sh).
add_library(mvip_command_flood STATIC command_flood.cpp)
target_include_directories(mvip_command_flood PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mvip_command_flood PUBLIC mvip_runtime)
add_executable(mvip-command-flood command_flood_main.cpp)
target_link_libraries(mvip-command-flood PRIVATE mvip_command_flood fmt::fmt)
mvip_add_test(NAME mvip_outsider_tests SOURCES outsider_test.cpp LIBS mvip_integration_support mvip_pki mvip_command_flood
              LABELS "integration;security" TIMEOUT 600 SERIAL SECURED)
if(MVIP_BUILD_TESTS)
  add_dependencies(mvip_outsider_tests mvip-plant mvip-sensing mvip-control mvip-allocation mvip-health mvip-calibration)
endif()
