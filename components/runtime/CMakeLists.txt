# mvip_runtime: what every component process has in common (options, clock,
# shutdown, health reporting, loop statistics), written once.
file(GLOB MVIP_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mvip_runtime STATIC ${MVIP_RUNTIME_SOURCES})
target_include_directories(mvip_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mvip_runtime PUBLIC mvip_bus CLI11::CLI11 spdlog::spdlog)

file(GLOB MVIP_RUNTIME_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*.cpp)
mvip_add_test(NAME mvip_runtime_tests SOURCES ${MVIP_RUNTIME_TESTS} LIBS mvip_runtime LABELS unit TIMEOUT 30)

# The loop-thread probes (testing/loop_probe.cpp): an OBJECT library, so
# that its operator new / malloc / pthread_mutex_lock end up in the test
# executable itself and replace the libraries' for the whole process.
add_library(mvip_loop_probe OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/testing/loop_probe.cpp)
target_link_libraries(mvip_loop_probe PUBLIC mvip_runtime ${CMAKE_DL_LIBS})

# mvip-bus-probe: the probes on the real backends (a measurement for
# docs/performance.md, not a test).
add_executable(mvip-bus-probe ${CMAKE_CURRENT_SOURCE_DIR}/testing/bus_probe_main.cpp)
target_link_libraries(mvip-bus-probe PRIVATE mvip_loop_probe mvip_runtime)
