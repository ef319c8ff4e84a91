add_library(mvip_bus_cyclone STATIC ../src/stub_cyclone.cpp)
target_link_libraries(mvip_bus_cyclone PUBLIC mvip_bus_api PRIVATE mvip_idl_cyclone)
