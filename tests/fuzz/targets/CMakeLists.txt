# The libFuzzer executables, in the clang build only (MVIP_FUZZ=ON, made by
# the fuzz_build test of ../CMakeLists.txt). One per ../<name>_fuzz.cpp,
# linked with -fsanitize=fuzzer into <build>/bin/fuzz_<name>; mvip_fuzzers
# builds them all and only the libraries they link.
set(MVIP_FUZZ_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_custom_target(mvip_fuzzers)

# mvip_add_fuzzer(name LIBS lib... [INCLUDES dir...])
function(mvip_add_fuzzer name)
  cmake_parse_arguments(F "" "" "LIBS;INCLUDES" ${ARGN})
  add_executable(fuzz_${name} ${MVIP_FUZZ_SOURCE_DIR}/${name}_fuzz.cpp)
  target_include_directories(fuzz_${name} PRIVATE ${MVIP_FUZZ_SOURCE_DIR} ${F_INCLUDES})
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS} spdlog::spdlog)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  add_dependencies(mvip_fuzzers fuzz_${name})
endfunction()

set(BUS ${PROJECT_SOURCE_DIR}/components/bus)
mvip_add_fuzzer(mode_command LIBS mvip_health_logic)
mvip_add_fuzzer(wire_fastdds LIBS mvip_bus_api mvip_idl_fastdds INCLUDES ${BUS}/fastdds)
mvip_add_fuzzer(wire_cyclone LIBS mvip_bus_api mvip_idl_cyclone INCLUDES ${BUS}/cyclone)
mvip_add_fuzzer(archive_record LIBS mvip_archive)
mvip_add_fuzzer(archive_file LIBS mvip_archive)
mvip_add_fuzzer(descriptor LIBS mvip_deployment)
mvip_add_fuzzer(platform LIBS mvip_core yaml-cpp)
mvip_add_fuzzer(pki_files LIBS mvip_pki mvip_bus_api)
