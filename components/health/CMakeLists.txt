# health: the mode manager and FDIR. mvip_health_logic holds the DDS-free
# classes (driven by plain calls with explicit times); main.cpp only wires
# them to the bus.
file(GLOB MVIP_HEALTH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER MVIP_HEALTH_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(mvip_health_logic STATIC ${MVIP_HEALTH_SOURCES})
target_include_directories(mvip_health_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mvip_health_logic PUBLIC mvip_bus_api mvip_core)

file(GLOB MVIP_HEALTH_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
if(MVIP_HEALTH_TESTS)
  mvip_add_test(NAME mvip_health_tests SOURCES ${MVIP_HEALTH_TESTS}
    LIBS mvip_health_logic rapidcheck rapidcheck_gtest LABELS unit TIMEOUT 60)
endif()
