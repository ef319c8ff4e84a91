# The flight loop in one process (InProcessLoop: the components' own stages
# chained in lock-step, no DDS) and the test that the linear analysis
# (mvip-analyze loop) describes it: cut-off and slopes of the simulated
# transmissibility against the analysis's.
add_library(mvip_in_process_loop STATIC in_process_loop.cpp)
target_include_directories(mvip_in_process_loop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mvip_in_process_loop PUBLIC mvip_plant_logic mvip_sensing_logic mvip_control_logic
                      mvip_allocation_logic mvip_verification_analysis)

mvip_add_test(NAME mvip_flown_loop_tests SOURCES test/flown_loop_test.cpp LIBS mvip_in_process_loop mvip_analyze_commands
              LABELS unit TIMEOUT 120)
