# plant: the simulated platform. mvip_plant_logic holds the DDS-free
# PlantSimulator, the fault-spec parser and the Pacers (driven by plain calls
# and a fake clock in the tests) and the PlantNode that wires them to the bus;
# main.cpp only calls runtime::component_main.
mvip_add_component(NAME plant TEST_LIBS mvip_loop_probe)
