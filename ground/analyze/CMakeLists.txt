# mvip-analyze: engineering CLI over the flight core (no DDS).
add_library(mvip_analyze_commands STATIC analyze_commands.cpp calibration_grid_tool.cpp value_list.cpp)
target_include_directories(mvip_analyze_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mvip_analyze_commands PUBLIC mvip_core nlohmann_json::nlohmann_json fmt::fmt)

add_executable(mvip-analyze main.cpp)
target_link_libraries(mvip-analyze PRIVATE mvip_analyze_commands CLI11::CLI11)

file(GLOB MVIP_ANALYZE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
mvip_add_test(NAME mvip_analyze_tests SOURCES ${MVIP_ANALYZE_TESTS} LIBS mvip_analyze_commands LABELS unit TIMEOUT 60)
target_compile_definitions(mvip_analyze_tests PRIVATE MVIP_ANALYZE_EXE="$<TARGET_FILE:mvip-analyze>")
add_dependencies(mvip_analyze_tests mvip-analyze)
