# Cross-vendor interoperability (Fast DDS 2.9 <-> Cyclone DDS 0.10) and
# network confinement. Every test is labelled `interop`, has a TIMEOUT and a
# DDS domain id of its own (20 + index) so that `ctest -j` runs do not
# cross-talk. docs/interop.md explains what each one proves.
add_library(mvip_interop_fixtures STATIC fixtures.cpp field_compare.cpp)
target_include_directories(mvip_interop_fixtures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mvip_interop_fixtures PUBLIC mvip_bus_api)

add_executable(interop_peer interop_peer.cpp)
target_link_libraries(interop_peer PRIVATE mvip_interop_fixtures mvip_bus CLI11::CLI11 Threads::Threads)
find_package(Threads REQUIRED)

set(PEER $<TARGET_FILE:interop_peer>)
set(RUN_PAIR ${CMAKE_CURRENT_SOURCE_DIR}/run_pair.sh)
set(PEER_TIMEOUT 12)    # each peer's own bound, seconds
set(TEST_TIMEOUT 30)    # CTest's backstop per test

# Must match MVIP_MESSAGE_TYPES: interop_type_list_matches_messages checks.
set(MVIP_INTEROP_TYPES SensorFrame StateEstimate WrenchCommand CoilCurrents HealthStatus
    ModeCommand CommandAck ModeState PlatformTelemetry Event CalibrationResult)
set(MVIP_INTEROP_PAIRS fast:cyclone cyclone:fast fast:fast cyclone:cyclone)

set(MVIP_INTEROP_DOMAIN 20)
# mvip_interop_pair(CASE case TYPE type PAIR w:r [READER_ARGS ...])
function(mvip_interop_pair)
  cmake_parse_arguments(P "" "CASE;TYPE;PAIR" "READER_ARGS" ${ARGN})
  string(REPLACE ":" ";" stacks ${P_PAIR})
  list(GET stacks 0 w)
  list(GET stacks 1 r)
  string(REPLACE "-" "_" case_id ${P_CASE})
  set(name interop_${case_id}_${w}_to_${r}_${P_TYPE})
  add_test(NAME ${name}
    COMMAND ${RUN_PAIR} ${PEER} ${w} ${r} ${P_TYPE} ${P_CASE} ${MVIP_INTEROP_DOMAIN} ${PEER_TIMEOUT} ${P_READER_ARGS})
  set_tests_properties(${name} PROPERTIES LABELS interop TIMEOUT ${TEST_TIMEOUT})
  math(EXPR next "${MVIP_INTEROP_DOMAIN} + 1")
  set(MVIP_INTEROP_DOMAIN ${next} PARENT_SCOPE)
endfunction()

# Every type, edge values, every direction (same-stack pairs are the baseline
# that tells a cross-vendor failure from a backend bug).
foreach(pair ${MVIP_INTEROP_PAIRS})
  foreach(type ${MVIP_INTEROP_TYPES})
    mvip_interop_pair(CASE values TYPE ${type} PAIR ${pair})
  endforeach()
  foreach(type HealthStatus CommandAck)
    mvip_interop_pair(CASE keyed TYPE ${type} PAIR ${pair})
  endforeach()
endforeach()

# Disposal (docs/interop.md, "Disposal"). Exact within one stack, and Fast ->
# Cyclone for CommandAck (an 8-byte key travels as its own key hash). Not
# across vendors otherwise, so those tests assert what the design relies on
# instead (--dispose-check tolerant): every data sample, before and after the
# dispose, arrives exact, nothing is rejected, and no instance received alive
# is ever reported disposed.
#  - Fast -> Cyclone, HealthStatus: Fast 2.9 sends only the key hash, which
#    for a string<32> key is an MD5; Cyclone cannot recover the key and drops
#    the dispose ("keyhash is MD5 and can't be converted to key value").
#  - Cyclone -> Fast: Fast 2.9 takes Cyclone's key-only payload for a key
#    hash and reports a phantom instance disposed (the backend gives it a
#    default key: "" or command id 0), never the real one.
foreach(type HealthStatus CommandAck)
  foreach(pair fast:fast cyclone:cyclone)
    mvip_interop_pair(CASE dispose TYPE ${type} PAIR ${pair})
  endforeach()
  mvip_interop_pair(CASE dispose TYPE ${type} PAIR cyclone:fast READER_ARGS --dispose-check tolerant)
endforeach()
mvip_interop_pair(CASE dispose TYPE CommandAck PAIR fast:cyclone)
mvip_interop_pair(CASE dispose TYPE HealthStatus PAIR fast:cyclone READER_ARGS --dispose-check tolerant)

# A reader that joins after everything was written gets the writer's
# transient-local history (the kCommandStatus profile).
foreach(type CommandAck ModeState CalibrationResult)
  foreach(pair fast:cyclone cyclone:fast)
    mvip_interop_pair(CASE late-join TYPE ${type} PAIR ${pair})
  endforeach()
endforeach()

# The command line refuses what it cannot run, naming the valid values.
set(EXPECT_FAILURE ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.sh)
add_test(NAME interop_peer_rejects_unknown_dds
  COMMAND ${EXPECT_FAILURE} "valid values are fast, cyclone" ${PEER} --dds foo --role writer --type SensorFrame)
add_test(NAME interop_peer_rejects_unknown_type
  COMMAND ${EXPECT_FAILURE} "valid values are all, SensorFrame" ${PEER} --dds fast --role writer --type Sensor)
add_test(NAME interop_peer_rejects_keyed_case_for_keyless_type
  COMMAND ${EXPECT_FAILURE} "SensorFrame has no key" ${PEER} --dds fast --role writer --type SensorFrame --case keyed
  --domain ${MVIP_INTEROP_DOMAIN} --timeout-s 5)
string(REPLACE ";" " " types_text "${MVIP_INTEROP_TYPES}")
add_test(NAME interop_type_list_matches_messages
  COMMAND sh -c "test \"$(\"$0\" --list-types | tr '\\n' ' ')\" = \"$1 \"" ${PEER} "${types_text}")
set_tests_properties(interop_peer_rejects_unknown_dds interop_peer_rejects_unknown_type
  interop_peer_rejects_keyed_case_for_keyless_type interop_type_list_matches_messages
  PROPERTIES LABELS interop TIMEOUT 10)
math(EXPR MVIP_INTEROP_DOMAIN "${MVIP_INTEROP_DOMAIN} + 1")

# Confinement: Fast binds 127.0.0.1 only, and no RTPS leaves loopback while
# both stacks exchange data (the capture needs root for tcpdump: skipped
# otherwise); unconfined configurations are refused (interop_checks_test).
set(CONFINEMENT ${CMAKE_CURRENT_SOURCE_DIR}/confinement_test.sh)
foreach(mode sockets capture)
  math(EXPR domain_b "${MVIP_INTEROP_DOMAIN} + 1")
  add_test(NAME interop_confinement_${mode}
    COMMAND ${CONFINEMENT} ${mode} ${PEER} ${MVIP_INTEROP_DOMAIN} ${domain_b})
  set_tests_properties(interop_confinement_${mode} PROPERTIES LABELS interop TIMEOUT 40 SKIP_RETURN_CODE 77)
  math(EXPR MVIP_INTEROP_DOMAIN "${MVIP_INTEROP_DOMAIN} + 2")
endforeach()

mvip_add_test(NAME interop_checks_test
  SOURCES fixtures_test.cpp confinement_refusal_test.cpp
  LIBS mvip_interop_fixtures mvip_bus
  LABELS interop TIMEOUT 30)
mvip_default_test_security()
