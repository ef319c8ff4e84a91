# The flight software: one folder per component. `core` is the DDS-free
# algorithms library every component builds on; `bus` is the typed seam to DDS.
add_subdirectory(core)
add_subdirectory(bus)
add_subdirectory(runtime)
add_subdirectory(health)
add_subdirectory(sensing)
add_subdirectory(allocation)
add_subdirectory(control)
add_subdirectory(calibration)
add_subdirectory(plant)
