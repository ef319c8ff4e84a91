# allocation: WrenchCommand (+ ModeState) -> CoilCurrents. mvip_allocation_logic
# holds the DDS-free AllocationStage (driven by plain calls in the tests) and
# the AllocationNode that wires it to the bus; main.cpp only calls
# runtime::component_main.
file(GLOB MVIP_ALLOCATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER MVIP_ALLOCATION_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(mvip_allocation_logic STATIC ${MVIP_ALLOCATION_SOURCES})
target_include_directories(mvip_allocation_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mvip_allocation_logic PUBLIC mvip_runtime mvip_core)

add_executable(mvip-allocation src/main.cpp)
target_link_libraries(mvip-allocation PRIVATE mvip_allocation_logic)

file(GLOB MVIP_ALLOCATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
if(MVIP_ALLOCATION_TESTS)
  mvip_add_test(NAME mvip_allocation_tests SOURCES ${MVIP_ALLOCATION_TESTS}
    LIBS mvip_allocation_logic LABELS unit TIMEOUT 60)
endif()
