# The telemetry archive (docs/archive.md): an SQLite file of XCDR1 samples,
# written by mvip-record, read by mvip-replay and mvip-archive.
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)

# SHA-256 of every IDL file and the struct names it defines, computed at
# configure time into a header; editing an IDL file re-runs CMake.
file(GLOB MVIP_ARCHIVE_IDL_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/idl/*.idl)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${MVIP_ARCHIVE_IDL_FILES})
set(MVIP_IDL_HASH_ENTRIES "")
foreach(idl ${MVIP_ARCHIVE_IDL_FILES})
  get_filename_component(idl_name ${idl} NAME)
  file(SHA256 ${idl} idl_sha)
  file(STRINGS ${idl} idl_structs REGEX "^[ \t]*struct[ \t]+[A-Za-z_0-9]+")
  foreach(line ${idl_structs})
    string(REGEX REPLACE "^[ \t]*struct[ \t]+([A-Za-z_0-9]+).*" "\\1" struct_name "${line}")
    string(APPEND MVIP_IDL_HASH_ENTRIES "    {\"mvip::${struct_name}\", \"${idl_name}\", \"${idl_sha}\"},\n")
  endforeach()
endforeach()
set(MVIP_ARCHIVE_GEN ${CMAKE_CURRENT_BINARY_DIR}/generated)
configure_file(idl_hashes.hpp.in ${MVIP_ARCHIVE_GEN}/mvip/archive/idl_hashes.hpp @ONLY)

# The IDL text itself, for the schemas of an MCAP export (omgidl).
set(MVIP_IDL_TEXT_ENTRIES "")
foreach(idl ${MVIP_ARCHIVE_IDL_FILES})
  get_filename_component(idl_name ${idl} NAME)
  file(READ ${idl} idl_text)
  string(APPEND MVIP_IDL_TEXT_ENTRIES "    {\"${idl_name}\", R\"mvipidl(${idl_text})mvipidl\"},\n")
endforeach()
configure_file(idl_texts.hpp.in ${MVIP_ARCHIVE_GEN}/mvip/archive/idl_texts.hpp @ONLY)

file(GLOB MVIP_ARCHIVE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mvip_archive STATIC ${MVIP_ARCHIVE_SOURCES})
target_include_directories(mvip_archive PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${MVIP_ARCHIVE_GEN})
find_package(ZLIB REQUIRED)  # CRC-32 of MCAP exports
target_link_libraries(mvip_archive PUBLIC mvip_runtime mvip_bus SQLite::SQLite3 nlohmann_json::nlohmann_json
  Threads::Threads PRIVATE ZLIB::ZLIB)

foreach(tool record replay archive)
  add_executable(mvip-${tool} tools/${tool}_main.cpp)
  target_link_libraries(mvip-${tool} PRIVATE mvip_archive CLI11::CLI11)
endforeach()

if(MVIP_BUILD_TESTS)
  add_subdirectory(test)
endif()

mvip_add_benchmark(NAME mvip_archive_bench SOURCES bench/archive_bench.cpp LIBS mvip_archive)
