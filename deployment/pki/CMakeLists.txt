# mvip-pki (docs/security.md): the CA, one identity per process and stack,
# governance and permissions generated from the bus's access table and
# signed by the CA. mvip_pki is the library (libcrypto); the tool's main
# adds the descriptor (mvip_deployment) to it.
add_library(mvip_pki STATIC src/pki.cpp src/documents.cpp src/openssl_objects.cpp)
target_include_directories(mvip_pki PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mvip_pki PUBLIC mvip_bus_api PRIVATE OpenSSL::Crypto)

add_executable(mvip-pki src/main.cpp)
target_link_libraries(mvip-pki PRIVATE mvip_deployment CLI11::CLI11)

file(GLOB MVIP_PKI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
if(MVIP_PKI_TESTS)
  mvip_add_test(NAME mvip_pki_tests SOURCES ${MVIP_PKI_TESTS} LIBS mvip_pki mvip_bus OpenSSL::Crypto LABELS unit TIMEOUT 60)
  target_include_directories(mvip_pki_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
endif()
