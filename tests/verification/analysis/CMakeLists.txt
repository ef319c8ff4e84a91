# mvip_verification_analysis: the figures of the verification campaign
# (issue #7) computed from a RunRecord, the gnuplot plots, the results.md
# builder and the regression bounds. DDS-free, so each metric is unit-tested
# on synthetic signals with known answers.
file(GLOB MVIP_VERIFICATION_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mvip_verification_analysis STATIC ${MVIP_VERIFICATION_ANALYSIS_SOURCES})
target_include_directories(mvip_verification_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mvip_verification_analysis PUBLIC mvip_core Eigen3::Eigen PRIVATE yaml-cpp)

file(GLOB MVIP_VERIFICATION_ANALYSIS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
if(MVIP_VERIFICATION_ANALYSIS_TESTS)
  mvip_add_test(NAME mvip_verification_analysis_tests SOURCES ${MVIP_VERIFICATION_ANALYSIS_TESTS}
    LIBS mvip_verification_analysis LABELS unit TIMEOUT 120)
endif()
