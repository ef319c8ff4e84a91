# allocation: WrenchCommand (+ ModeState) -> CoilCurrents. mvip_allocation_logic
# holds the DDS-free AllocationStage (driven by plain calls in the tests) and
# the AllocationNode that wires it to the bus; main.cpp only calls
# runtime::component_main.
mvip_add_component(NAME allocation TEST_LIBS mvip_loop_probe)
