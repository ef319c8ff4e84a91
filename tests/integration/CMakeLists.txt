# Multi-process integration tests: the flight components as separate
# processes on a private DDS domain per test, commanded through the ground
# console's CommandClient. RUN_SERIAL: each test runs a whole 2 kHz system,
# and two at once on a 2-core machine would only measure the scheduler.
file(GLOB MVIP_IT_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER MVIP_IT_SUPPORT EXCLUDE REGEX "_test\\.cpp$")
# FlightSystem and PlatformProbe are free of gtest (mvip-verify uses them too);
# mvip_integration_support adds gtest for system_test_support.hpp.
add_library(mvip_system_harness STATIC ${MVIP_IT_SUPPORT})
target_include_directories(mvip_system_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mvip_system_harness PUBLIC mvip_ground_link mvip_runtime mvip_core mvip_pki)
target_compile_definitions(mvip_system_harness PUBLIC MVIP_BUILD_DIR="${CMAKE_BINARY_DIR}")
add_library(mvip_integration_support INTERFACE)
target_link_libraries(mvip_integration_support INTERFACE mvip_system_harness GTest::gtest)

file(GLOB MVIP_IT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER MVIP_IT_TESTS EXCLUDE REGEX "/(replay|calibration|mode_cycling)_test\\.cpp$")
mvip_add_test(NAME mvip_integration_tests SOURCES ${MVIP_IT_TESTS} LIBS mvip_integration_support
              LABELS integration TIMEOUT 240 SERIAL SECURED)
# The cross-vendor replay tests are interop tests too (label interop, names
# containing "Replay"): a live run recorded on one stack, replayed on the other.
mvip_add_test(NAME mvip_replay_tests SOURCES replay_test.cpp LIBS mvip_integration_support
              LABELS "integration;interop" TIMEOUT 240 SERIAL SECURED)
# CALIBRATE runs for about 30 s of platform time, plus the modes around it:
# its own binary, so its longer bound does not loosen the others'.
mvip_add_test(NAME mvip_calibration_system_tests SOURCES calibration_test.cpp LIBS mvip_integration_support
              LABELS integration TIMEOUT 480 SERIAL SECURED)
# Six mode cycles with a CALIBRATE among them, and cycles on the shaken stator.
mvip_add_test(NAME mvip_mode_cycling_system_tests SOURCES mode_cycling_test.cpp LIBS mvip_integration_support
              LABELS integration TIMEOUT 600 SERIAL SECURED)
set(MVIP_SYSTEM_EXECUTABLES mvip-ground mvip-record mvip-replay mvip-archive mvip-plant mvip-sensing mvip-control
    mvip-allocation mvip-health mvip-calibration)
if(MVIP_BUILD_TESTS)
  add_dependencies(mvip_integration_tests ${MVIP_SYSTEM_EXECUTABLES})
  add_dependencies(mvip_replay_tests ${MVIP_SYSTEM_EXECUTABLES})
  add_dependencies(mvip_calibration_system_tests ${MVIP_SYSTEM_EXECUTABLES})
  add_dependencies(mvip_mode_cycling_system_tests ${MVIP_SYSTEM_EXECUTABLES})
endif()
