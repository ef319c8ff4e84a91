add_library(mvip_bus_fastdds STATIC ../src/stub_fastdds.cpp)
target_link_libraries(mvip_bus_fastdds PUBLIC mvip_bus_api PRIVATE mvip_idl_fastdds)
