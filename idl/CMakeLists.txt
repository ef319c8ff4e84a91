# Code generation for both DDS stacks from the same IDL files, at build time,
# into the build tree (nothing generated is committed). Editing any IDL file
# regenerates both sides.
#
#   mvip_idl_fastdds  - fastddsgen C++ types + PubSubTypes (no -typeobject:
#                       Cyclone would reject the type information, see docs/interop.md)
#   mvip_idl_cyclone  - idlc C types + topic descriptors
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(CycloneDDS REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)
find_program(IDLC idlc REQUIRED)

file(GLOB MVIP_IDL_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.idl)
set(FAST_OUT ${CMAKE_CURRENT_BINARY_DIR}/fastdds)
set(CYC_OUT ${CMAKE_CURRENT_BINARY_DIR}/cyclone)
file(MAKE_DIRECTORY ${FAST_OUT} ${CYC_OUT})

set(FAST_SOURCES)
set(CYC_SOURCES)
foreach(idl ${MVIP_IDL_FILES})
  get_filename_component(stem ${idl} NAME_WE)
  list(APPEND FAST_SOURCES ${FAST_OUT}/${stem}.cxx ${FAST_OUT}/${stem}PubSubTypes.cxx)
  list(APPEND CYC_SOURCES ${CYC_OUT}/${stem}.c)
  # idlc starts in 20 ms: one call per file keeps the dependency exact.
  add_custom_command(
    OUTPUT ${CYC_OUT}/${stem}.c ${CYC_OUT}/${stem}.h
    COMMAND ${IDLC} -Wno-implicit-extensibility -I ${CMAKE_CURRENT_SOURCE_DIR} -o ${CYC_OUT} ${idl}
    DEPENDS ${MVIP_IDL_FILES}
    COMMENT "idlc ${stem}.idl"
    VERBATIM)
endforeach()

# fastddsgen starts a JVM (about 1 s): one call for every file. Its
# preprocessed copies go to <tempdir>/<name>.idl.cc, by default in /tmp: two
# build trees generating at once overwrite each other's, so each tree has its
# own temporary directory.
set(FAST_TMP ${CMAKE_CURRENT_BINARY_DIR}/fastddsgen-tmp)
file(MAKE_DIRECTORY ${FAST_TMP})
add_custom_command(
  OUTPUT ${FAST_SOURCES}
  COMMAND ${FASTDDSGEN} -cs -replace -t ${FAST_TMP} -d ${FAST_OUT} -I ${CMAKE_CURRENT_SOURCE_DIR} ${MVIP_IDL_FILES}
  DEPENDS ${MVIP_IDL_FILES}
  COMMENT "fastddsgen ${MVIP_IDL_FILES}"
  VERBATIM)

add_library(mvip_idl_fastdds STATIC ${FAST_SOURCES})
target_include_directories(mvip_idl_fastdds SYSTEM PUBLIC ${FAST_OUT})
target_link_libraries(mvip_idl_fastdds PUBLIC fastrtps fastcdr)
target_compile_options(mvip_idl_fastdds PRIVATE -w)
set_target_properties(mvip_idl_fastdds PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(mvip_idl_cyclone STATIC ${CYC_SOURCES})
target_include_directories(mvip_idl_cyclone SYSTEM PUBLIC ${CYC_OUT})
target_link_libraries(mvip_idl_cyclone PUBLIC CycloneDDS::ddsc)
target_compile_options(mvip_idl_cyclone PRIVATE -w)
set_target_properties(mvip_idl_cyclone PROPERTIES POSITION_INDEPENDENT_CODE ON)
