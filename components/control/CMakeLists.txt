# control: StateEstimate (+ ModeState, CalibrationResult, CoilCurrents) ->
# WrenchCommand and decimated PlatformTelemetry. mvip_control_logic holds the
# DDS-free ControlLaw (driven by plain calls in the tests) and the ControlNode
# that wires it to the bus; main.cpp only calls runtime::component_main.
mvip_add_component(NAME control TEST_LIBS mvip_loop_probe)
