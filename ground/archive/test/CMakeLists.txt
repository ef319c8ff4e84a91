# Unit tests of the archive library (label unit), and the process tests of
# the tools (label interop): record a synthetic publisher, replay it across
# stacks while the other stack records, diff; bad files; kill -9. Every
# process test uses DDS domain 17 and holds the domain_17 lock, so they
# never run at the same time as each other.
mvip_add_test(NAME mvip_archive_tests
  SOURCES archive_file_test.cpp inspect_test.cpp replay_record_logic_test.cpp recorder_on_bus_test.cpp
    mcap_export_test.cpp
  LIBS mvip_archive mvip_interop_fixtures LABELS unit TIMEOUT 60)
# The MCAP export is read back with the reference reader and Foxglove's
# deserializer on Node.js (npm packages of ground/web, installed by
# deployment/install-deps.sh).
find_program(MVIP_NODE_EXE node REQUIRED)
target_compile_definitions(mvip_archive_tests PRIVATE MVIP_NODE="${MVIP_NODE_EXE}"
  MVIP_MCAP_DUMP="${PROJECT_SOURCE_DIR}/ground/web/tools/mcap-dump.mjs")

# Byte equality with Fast DDS's generated serializer: needs the generated
# types and the backend's copies (components/bus/fastdds/fast_wire.hpp).
mvip_add_test(NAME mvip_cdr_fastdds_tests SOURCES cdr_fastdds_test.cpp
  LIBS mvip_bus_api mvip_interop_fixtures mvip_idl_fastdds LABELS unit TIMEOUT 60)
target_include_directories(mvip_cdr_fastdds_tests PRIVATE ${PROJECT_SOURCE_DIR}/components/bus/fastdds)

# Publishes the interop edge-value script of every type, for the recorder.
add_executable(mvip-archive-synth synthetic_publisher.cpp)
target_link_libraries(mvip-archive-synth PRIVATE mvip_archive mvip_interop_fixtures CLI11::CLI11)

set(ARCHIVE_TOOLS $<TARGET_FILE:mvip-record> $<TARGET_FILE:mvip-replay> $<TARGET_FILE:mvip-archive>
  $<TARGET_FILE:mvip-archive-synth>)
set(ARCHIVE_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/archive_process_test.sh)
# record_disk_full and record_read_only mount in a mount namespace of their
# own (root); elsewhere they report skipped (77).
foreach(scenario replay_fast_to_cyclone replay_cyclone_to_fast record_kill9 record_disk_full record_read_only
        bad_files)
  add_test(NAME archive_${scenario} COMMAND ${ARCHIVE_SCRIPT} ${scenario} ${ARCHIVE_TOOLS})
  set_tests_properties(archive_${scenario} PROPERTIES LABELS interop TIMEOUT 90 RESOURCE_LOCK mvip_dds_domain_17
                       SKIP_RETURN_CODE 77)
endforeach()
mvip_default_test_security()
