# The web ground console (mvip-ground serve, docs/operations.md "Web
# console"): an HTTP + WebSocket server on Boost.Beast (mvip_ground_web)
# serving the Open MCT application in app/ with the MVIP plugins. The npm
# packages (Open MCT, puppeteer-core for the browser tests, the MCAP reader
# check) are pinned by package-lock.json and installed by
# deployment/install-deps.sh into node_modules/ here.
find_package(Boost 1.74 REQUIRED)
file(GLOB MVIP_GROUND_WEB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mvip_ground_web STATIC ${MVIP_GROUND_WEB_SOURCES})
target_include_directories(mvip_ground_web PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mvip_ground_web PUBLIC mvip_ground_link mvip_archive Boost::headers nlohmann_json::nlohmann_json)
target_compile_definitions(mvip_ground_web PRIVATE BOOST_BEAST_USE_STD_STRING_VIEW)

if(MVIP_BUILD_TESTS)
  add_subdirectory(test)
endif()
