# mvip_core: the flight algorithms (pose, actuator model, linearisation,
# allocation, control, rectification) and the plant physics. No DDS here, so
# everything can be unit-tested and benchmarked alone.
file(GLOB MVIP_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mvip_core STATIC ${MVIP_CORE_SOURCES})
target_include_directories(mvip_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mvip_core PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)
target_compile_definitions(mvip_core PUBLIC
  MVIP_DEFAULT_PLATFORM_FILE="${MVIP_DEPLOYMENT_DIR}/platform/default.yaml")
set_target_properties(mvip_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Each test/*.cpp is one behaviour-named test file; all share one executable
# to keep link time low on a 2-core machine.
file(GLOB MVIP_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*.cpp)
if(MVIP_CORE_TESTS)
  mvip_add_test(NAME mvip_core_tests SOURCES ${MVIP_CORE_TESTS}
    LIBS mvip_core rapidcheck rapidcheck_gtest LABELS unit TIMEOUT 120)
endif()

file(GLOB MVIP_CORE_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
if(MVIP_CORE_BENCHES)
  mvip_add_benchmark(NAME mvip_core_bench SOURCES ${MVIP_CORE_BENCHES} LIBS mvip_core)
endif()
