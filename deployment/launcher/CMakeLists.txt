# Deployment to the onboard computers' partitions (docs/deployment.md):
# mvip_deployment holds the DDS-free descriptor loader, launch plan, DDS
# profile writer and supervisor (tested with a fake clock and fake
# processes); mvip-launch and mvip-host are thin mains over it.
file(GLOB MVIP_DEPLOYMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER MVIP_DEPLOYMENT_SOURCES EXCLUDE REGEX "_main\\.cpp$")
add_library(mvip_deployment STATIC ${MVIP_DEPLOYMENT_SOURCES})
target_include_directories(mvip_deployment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mvip_deployment PUBLIC mvip_runtime mvip_pki yaml-cpp nlohmann_json::nlohmann_json spdlog::spdlog)
target_compile_definitions(mvip_deployment PRIVATE MVIP_DDS_CONFIG_DIR="${MVIP_DEPLOYMENT_DIR}/dds")

add_executable(mvip-host src/host_main.cpp)
target_link_libraries(mvip-host PRIVATE mvip_plant_logic mvip_sensing_logic mvip_control_logic mvip_allocation_logic
                                        mvip_health_logic mvip_calibration_logic)
add_executable(mvip-launch src/launch_main.cpp)
target_link_libraries(mvip-launch PRIVATE mvip_deployment)
target_compile_definitions(mvip-launch PRIVATE MVIP_BUILD_DIR="${CMAKE_BINARY_DIR}")

mvip_add_test(NAME mvip_deployment_tests SOURCES test/descriptor_test.cpp test/plan_test.cpp test/supervisor_test.cpp
              test/security_plan_test.cpp
              LIBS mvip_deployment LABELS unit TIMEOUT 30)
target_compile_definitions(mvip_deployment_tests PRIVATE MVIP_DEPLOYMENT_DIR="${MVIP_DEPLOYMENT_DIR}")
add_subdirectory(integration)
