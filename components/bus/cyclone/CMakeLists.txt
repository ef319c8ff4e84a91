# Cyclone DDS 0.10 (C API) backend of the bus seam. Private to mvip_bus:
# no Cyclone header reaches a public header.
find_package(tinyxml2 REQUIRED)  # confinement check of the XML configuration
file(GLOB MVIP_BUS_CYCLONE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mvip_bus_cyclone STATIC ${MVIP_BUS_CYCLONE_SOURCES})
target_link_libraries(mvip_bus_cyclone PUBLIC mvip_bus_api PRIVATE mvip_idl_cyclone tinyxml2::tinyxml2)
set_target_properties(mvip_bus_cyclone PROPERTIES POSITION_INDEPENDENT_CODE ON)
