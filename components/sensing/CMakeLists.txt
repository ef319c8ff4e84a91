# sensing: SensorFrame -> StateEstimate. mvip_sensing_logic holds the DDS-free
# StateEstimator (driven by plain calls in the tests) and the SensingNode that
# wires it to the bus; main.cpp only calls runtime::component_main.
mvip_add_component(NAME sensing TEST_LIBS mvip_loop_probe)
