# mvip-verify: the verification campaign (issue #7). It runs the whole flight
# system (tests/integration's FlightSystem), records each run, computes the
# figures with mvip_verification_analysis and writes docs/results.md.
file(GLOB MVIP_VERIFY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/scenarios/*.cpp)
list(FILTER MVIP_VERIFY_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(mvip_verification_runner STATIC ${MVIP_VERIFY_SOURCES})
target_include_directories(mvip_verification_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mvip_verification_runner PUBLIC mvip_verification_analysis mvip_system_harness mvip_control_logic)
target_compile_definitions(mvip_verification_runner PUBLIC
  MVIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MVIP_VERIFY_BOUNDS="${CMAKE_CURRENT_SOURCE_DIR}/../bounds.yaml")

# The build stamp: which commit and tree the executable is built from,
# regenerated at every build (rewritten only when it changes).
set(MVIP_VERIFY_STAMP ${CMAKE_CURRENT_BINARY_DIR}/build_stamp.cpp)
add_custom_target(mvip_verify_build_stamp
  COMMAND ${CMAKE_COMMAND} -DREPO=${PROJECT_SOURCE_DIR} -DOUT=${MVIP_VERIFY_STAMP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/build_stamp.cmake
  BYPRODUCTS ${MVIP_VERIFY_STAMP}
  COMMENT "mvip-verify build stamp" VERBATIM)
add_executable(mvip-verify src/main.cpp ${MVIP_VERIFY_STAMP})
add_dependencies(mvip-verify mvip_verify_build_stamp)
target_link_libraries(mvip-verify PRIVATE mvip_verification_runner CLI11::CLI11)
add_dependencies(mvip-verify mvip-plant mvip-sensing mvip-control mvip-allocation mvip-health mvip-calibration)

file(GLOB MVIP_VERIFY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
mvip_add_test(NAME mvip_verification_runner_tests SOURCES ${MVIP_VERIFY_TESTS} LIBS mvip_verification_runner
              LABELS unit TIMEOUT 60)

# docs/results.md as committed against git (label provenance): a clean commit
# of this history, no machine path; the code changed since is printed.
mvip_add_test(NAME mvip_results_provenance SOURCES provenance/results_provenance_test.cpp LIBS mvip_verification_runner
              LABELS provenance TIMEOUT 60)

# The CI subset: the headline figures against the bounds, never into docs/.
mvip_add_test(NAME mvip_verification_ci SOURCES ci/verification_ci_test.cpp LIBS mvip_runtime
              LABELS verification TIMEOUT 300 SERIAL)
if(MVIP_BUILD_TESTS)
  target_compile_definitions(mvip_verification_ci PRIVATE MVIP_VERIFY_EXE="$<TARGET_FILE:mvip-verify>"
                             MVIP_VERIFY_CI_OUT="${CMAKE_BINARY_DIR}/verify-ci")
  add_dependencies(mvip_verification_ci mvip-verify)
endif()
