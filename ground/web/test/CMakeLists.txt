mvip_add_test(NAME mvip_ground_web_tests SOURCES web_feed_test.cpp page_outbox_test.cpp LIBS mvip_ground_web LABELS unit TIMEOUT 60)
target_include_directories(mvip_ground_web_tests PRIVATE ${PROJECT_SOURCE_DIR}/ground/web/src)

# The web console in a real browser (label web): headless Debian chromium
# driven by puppeteer-core (ground/web/node_modules), against the simulated
# system on DDS domain 52. Screenshots go to build/ground/web/test/browser/.
find_program(MVIP_NODE_EXE node REQUIRED)
add_test(NAME web_console_in_a_browser
  COMMAND ${MVIP_NODE_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/web_console_browser_test.mjs ${PROJECT_BINARY_DIR}
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/browser 52)
# Serial: the flight processes' SCHED_FIFO loops plus another test's would
# starve the browser's renderer on two cores. The plant runs in lock-step at
# most at real time (the test's header says why); that a busy normal program
# beside the flight software delays neither FDIR's evidence nor a loop hop in
# real time is measured by the soak (tests/soak/run-soak.sh --stress-cpus;
# docs/deployment.md, "Real-time settings"), not asserted here.
set_tests_properties(web_console_in_a_browser PROPERTIES LABELS web TIMEOUT 240 RUN_SERIAL TRUE
  RESOURCE_LOCK mvip_dds_domain_52)

# The server's HTTP API and its answers to bad requests (curl, DDS domain 53).
add_test(NAME web_console_http_api
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/http_api_test.sh $<TARGET_FILE:mvip-ground> unused
          ${CMAKE_CURRENT_BINARY_DIR}/http 53)
set_tests_properties(web_console_http_api PROPERTIES LABELS unit TIMEOUT 60 RESOURCE_LOCK mvip_dds_domain_53)

# The browser test makes its own identities (mvip-pki) and runs secured; the
# others opt out explicitly, as mvip_add_test's do (docs/security.md, "Tests").
set_property(TEST web_console_in_a_browser APPEND PROPERTY ENVIRONMENT "MVIP_SECURITY=on")
mvip_default_test_security()
