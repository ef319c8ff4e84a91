# mvip_runtime: what every component process has in common (options, clock,
# shutdown, health reporting, loop statistics), written once.
file(GLOB MVIP_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mvip_runtime STATIC ${MVIP_RUNTIME_SOURCES})
target_include_directories(mvip_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mvip_runtime PUBLIC mvip_bus CLI11::CLI11 spdlog::spdlog)

file(GLOB MVIP_RUNTIME_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*.cpp)
mvip_add_test(NAME mvip_runtime_tests SOURCES ${MVIP_RUNTIME_TESTS} LIBS mvip_runtime LABELS unit TIMEOUT 30)
