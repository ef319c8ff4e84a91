# health: the mode manager and FDIR. mvip_health_logic holds the DDS-free
# ModeManager and FaultMonitor (driven by plain calls with explicit times)
# and the HealthNode that wires them to the bus; main.cpp only calls
# runtime::component_main.
mvip_add_component(NAME health TEST_LIBS rapidcheck rapidcheck_gtest)
