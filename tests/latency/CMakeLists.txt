# mvip-latency: end-to-end loop latency across processes and the ping-pong
# baselines (seam and bare vendor API). A measuring tool: speed targets live
# in docs/performance.md, never in the tests below.
#   mvip_latency_stats - DDS-free statistics, matching, report (the echo child is a runtime::ChildProcess)
#   mvip_latency_dds   - the ping links (seam, bare Fast DDS, bare Cyclone) and the loop probe;
#                        each bare link in its own library because both generators
#                        name their header coil_currents.h
add_library(mvip_latency_stats STATIC
  src/latency_samples.cpp src/loop_matcher.cpp src/pingpong.cpp src/latency_report.cpp src/process_cpu.cpp
  src/bench_table.cpp src/cpu_poller.cpp)
target_include_directories(mvip_latency_stats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mvip_latency_stats PUBLIC mvip_runtime nlohmann_json::nlohmann_json)

add_library(mvip_latency_bare_fastdds STATIC src/ping_link_fastdds.cpp)
target_link_libraries(mvip_latency_bare_fastdds PUBLIC mvip_latency_stats PRIVATE mvip_idl_fastdds)
add_library(mvip_latency_bare_cyclone STATIC src/ping_link_cyclone.cpp)
target_link_libraries(mvip_latency_bare_cyclone PUBLIC mvip_latency_stats PRIVATE mvip_idl_cyclone)
add_library(mvip_latency_dds STATIC src/ping_link_seam.cpp src/loop_probe.cpp src/commands.cpp)
target_link_libraries(mvip_latency_dds PUBLIC mvip_latency_stats PRIVATE mvip_latency_bare_fastdds mvip_latency_bare_cyclone)

add_executable(mvip-latency src/main.cpp)
target_link_libraries(mvip-latency PRIVATE mvip_latency_dds)
add_executable(mvip-cpu-poller src/cpu_poller_main.cpp)
target_link_libraries(mvip-cpu-poller PRIVATE mvip_latency_stats CLI11::CLI11)

file(GLOB MVIP_LATENCY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
mvip_add_test(NAME mvip_latency_tests SOURCES ${MVIP_LATENCY_TESTS} LIBS mvip_latency_stats LABELS unit TIMEOUT 30)

# On-bus smoke test of the ping-pong: seam and bare, both stacks, 1 s each, domain 16.
if(MVIP_BUILD_TESTS)
  foreach(stack fast cyclone)
    foreach(layer seam bare)
      add_test(NAME latency_pingpong_${stack}_${layer}
        COMMAND mvip-latency pingpong --dds ${stack} --layer ${layer} --duration 1 --domain 16 --json)
      set_tests_properties(latency_pingpong_${stack}_${layer} PROPERTIES
        LABELS interop TIMEOUT 60 RESOURCE_LOCK dds_domain_16)
    endforeach()
  endforeach()
  # The bare baseline obeys the network rule too: an unconfined profile is refused.
  set(EXPECT_FAILURE ${PROJECT_SOURCE_DIR}/tests/interop/expect_failure.sh)
  add_test(NAME latency_bare_fast_refuses_missing_profile
    COMMAND ${CMAKE_COMMAND} -E env MVIP_FASTDDS_PROFILE=/nonexistent/profile.xml
            ${EXPECT_FAILURE} "refusing to start" $<TARGET_FILE:mvip-latency> pingpong --dds fast --layer bare --duration 1 --domain 16)
  add_test(NAME latency_bare_cyclone_refuses_multicast_config
    COMMAND ${CMAKE_COMMAND} -E env "CYCLONEDDS_URI=<CycloneDDS><Domain><General><AllowMulticast>true</AllowMulticast></General></Domain></CycloneDDS>"
            ${EXPECT_FAILURE} "refusing to start" $<TARGET_FILE:mvip-latency> pingpong --dds cyclone --layer bare --duration 1 --domain 16)
  set_tests_properties(latency_bare_fast_refuses_missing_profile latency_bare_cyclone_refuses_multicast_config
    PROPERTIES LABELS interop TIMEOUT 30)
  # The loop benchmark (run-benchmark.sh) end to end at a few seconds per
  # configuration: checks only that the table is complete and well formed.
  # Serial: it runs whole loops (and RouDi) and measures CPU.
  add_test(NAME latency_bench_smoke COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-bench-smoke.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(latency_bench_smoke PROPERTIES LABELS bench-smoke TIMEOUT 900 RUN_SERIAL TRUE)
endif()
mvip_default_test_security()
