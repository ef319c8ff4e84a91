# mvip-ground: the operator console. mvip_ground_link holds the DDS-free
# logic (mode names, command ids, AckTracker, ConsoleState, TelemetryLimits,
# the screens) and the thin bus adapters (Inbox, CommandClient, BusView,
# the subcommands); src/main.cpp only calls run_console.
file(GLOB MVIP_GROUND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER MVIP_GROUND_SOURCES EXCLUDE REGEX "/(main|console_app)\\.cpp$")
add_library(mvip_ground_link STATIC ${MVIP_GROUND_SOURCES})
target_include_directories(mvip_ground_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# mvip_health_logic for ModeTimeouts only: health's default goal timeouts and
# the 600 s bound, so the console waits as long as health does.
# mvip_archive for `history --archive`.
target_link_libraries(mvip_ground_link PUBLIC mvip_runtime mvip_core mvip_health_logic mvip_archive
                      nlohmann_json::nlohmann_json fmt::fmt)

# The command line itself, on top of the console logic and the web console
# (ground/web, whose server uses mvip_ground_link: hence a library of its own).
add_library(mvip_ground_app STATIC src/console_app.cpp)
target_link_libraries(mvip_ground_app PUBLIC mvip_ground_link mvip_ground_web)
target_compile_definitions(mvip_ground_app PRIVATE MVIP_WEB_ROOT="${PROJECT_SOURCE_DIR}/ground/web")
add_executable(mvip-ground src/main.cpp)
target_link_libraries(mvip-ground PRIVATE mvip_ground_app)

file(GLOB MVIP_GROUND_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
if(MVIP_BUILD_TESTS AND MVIP_GROUND_TESTS)
  mvip_add_test(NAME mvip_ground_console_tests SOURCES ${MVIP_GROUND_TESTS} LIBS mvip_ground_app LABELS unit TIMEOUT 60)
  target_compile_definitions(mvip_ground_console_tests PRIVATE MVIP_GROUND_EXE="$<TARGET_FILE:mvip-ground>")
  add_dependencies(mvip_ground_console_tests mvip-ground)
endif()
