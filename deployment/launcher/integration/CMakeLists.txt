# The launcher's process tests (docs/deployment.md, "Tests"): mvip-launch
# started for real on descriptors the tests write, on DDS domains 50-59.
# RUN_SERIAL: they run whole flight systems; the two-computer test also
# builds network namespaces (skipped where that is not permitted).
file(GLOB MVIP_LAUNCH_IT_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER MVIP_LAUNCH_IT_SUPPORT EXCLUDE REGEX "_test\\.cpp$")
file(GLOB MVIP_LAUNCH_IT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
mvip_add_test(NAME mvip_launcher_process_tests SOURCES ${MVIP_LAUNCH_IT_SUPPORT} ${MVIP_LAUNCH_IT_TESTS}
              LIBS mvip_integration_support mvip_deployment LABELS integration TIMEOUT 150 SERIAL)
if(MVIP_BUILD_TESTS)
  add_dependencies(mvip_launcher_process_tests mvip-launch mvip-host mvip-ground mvip-plant mvip-sensing mvip-control
                   mvip-allocation mvip-health mvip-calibration)
endif()
