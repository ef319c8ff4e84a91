# plant: the simulated platform. mvip_plant_logic holds the DDS-free
# PlantSimulator, the fault-spec parser and the Pacers (driven by plain calls
# and a fake clock in the tests) and the PlantNode that wires them to the bus;
# main.cpp only calls runtime::component_main.
file(GLOB MVIP_PLANT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER MVIP_PLANT_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(mvip_plant_logic STATIC ${MVIP_PLANT_SOURCES})
target_include_directories(mvip_plant_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mvip_plant_logic PUBLIC mvip_runtime mvip_core)

add_executable(mvip-plant src/main.cpp)
target_link_libraries(mvip-plant PRIVATE mvip_plant_logic)

file(GLOB MVIP_PLANT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
if(MVIP_PLANT_TESTS)
  mvip_add_test(NAME mvip_plant_tests SOURCES ${MVIP_PLANT_TESTS}
    LIBS mvip_plant_logic LABELS unit TIMEOUT 60)
endif()
