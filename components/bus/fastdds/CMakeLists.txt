# Fast DDS 2.9 backend of the bus seam. Three translation units on purpose
# (Fast DDS headers are heavy): confinement, participant + QoS, endpoints.
add_library(mvip_bus_fastdds STATIC fast_confinement.cpp fast_participant.cpp fast_endpoints.cpp)
target_link_libraries(mvip_bus_fastdds PUBLIC mvip_bus_api PRIVATE mvip_idl_fastdds)
