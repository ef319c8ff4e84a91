# The typed bus seam. mvip_bus_api: message types, topics, QoS profiles,
# participant interface, stack selection (no DDS headers). One backend per
# stack implements it; mvip_bus adds create_participant(), which picks the
# backend at run time.
add_library(mvip_bus_api STATIC
  src/qos.cpp src/participant_config.cpp src/messages.cpp src/wire_bounds.cpp src/cdr.cpp
  src/access.cpp src/security.cpp src/fault_counters.cpp src/shm_files.cpp)
target_include_directories(mvip_bus_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mvip_bus_api PUBLIC mvip_core PRIVATE OpenSSL::Crypto)
# Cyclone loads its security plugins by absolute path (shared/dds-facts.md).
set(MVIP_CYCLONE_SECURITY_DIR "/usr/lib/x86_64-linux-gnu/libddsc0debian" CACHE PATH "folder of libdds_security_*.so")
target_compile_definitions(mvip_bus_api PRIVATE MVIP_DDS_CONFIG_DIR="${MVIP_DEPLOYMENT_DIR}/dds"
                                                MVIP_CYCLONE_SECURITY_DIR="${MVIP_CYCLONE_SECURITY_DIR}")
set_target_properties(mvip_bus_api PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_subdirectory(fastdds)
add_subdirectory(cyclone)

add_library(mvip_bus STATIC src/create_participant.cpp)
target_link_libraries(mvip_bus PUBLIC mvip_bus_api PRIVATE mvip_bus_fastdds mvip_bus_cyclone)

file(GLOB MVIP_BUS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*.cpp)
if(MVIP_BUS_TESTS)
  mvip_add_test(NAME mvip_bus_tests SOURCES ${MVIP_BUS_TESTS} LIBS mvip_bus LABELS unit TIMEOUT 60)
  target_compile_definitions(mvip_bus_tests PRIVATE MVIP_DDS_CONFIG_DIR="${MVIP_DEPLOYMENT_DIR}/dds")
  # fastdds_received_bytes_test.cpp drives the Fast DDS backend's private headers
  target_include_directories(mvip_bus_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fastdds)
  target_link_libraries(mvip_bus_tests PRIVATE mvip_idl_fastdds)
endif()
