# calibration: ModeState + WrenchCommand + StateEstimate -> CalibrationResult
# (+ Event 800 on abort). mvip_calibration_logic holds the DDS-free
# CalibrationRun (pairing, envelope, timeout, convergence, result) and the
# CalibrationNode that wires it to the bus; main.cpp only calls
# runtime::component_main.
mvip_add_component(NAME calibration)
