# sensing: SensorFrame -> StateEstimate. mvip_sensing_logic holds the DDS-free
# StateEstimator (driven by plain calls in the tests) and the SensingNode that
# wires it to the bus; main.cpp only calls runtime::component_main.
file(GLOB MVIP_SENSING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER MVIP_SENSING_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(mvip_sensing_logic STATIC ${MVIP_SENSING_SOURCES})
target_include_directories(mvip_sensing_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mvip_sensing_logic PUBLIC mvip_runtime mvip_core)

add_executable(mvip-sensing src/main.cpp)
target_link_libraries(mvip-sensing PRIVATE mvip_sensing_logic)

file(GLOB MVIP_SENSING_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
if(MVIP_SENSING_TESTS)
  mvip_add_test(NAME mvip_sensing_tests SOURCES ${MVIP_SENSING_TESTS}
    LIBS mvip_sensing_logic LABELS unit TIMEOUT 60)
endif()
