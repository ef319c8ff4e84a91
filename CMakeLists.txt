cmake_minimum_required(VERSION 3.22)
project(mvip VERSION 0.1.0 DESCRIPTION "Maglev vibration isolation platform flight software" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

option(MVIP_BUILD_TESTS "Build unit, interop and integration tests" ON)
option(MVIP_BUILD_BENCHMARKS "Build Google Benchmark targets" ON)
# The libFuzzer build (tests/fuzz, docs/security.md "Fuzzing"): made by the
# fuzz_build test with clang into <build>/fuzz, benchmarks off;
# everything is compiled with the sanitizers and coverage instrumentation,
# and only the fuzzers and what they link are built (target mvip_fuzzers).
option(MVIP_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
if(MVIP_FUZZ)
  add_compile_options(-O1 -gline-tables-only -fno-omit-frame-pointer
                      -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(OpenSSL 3 REQUIRED)  # DDS Security: the bus's file checks, mvip-pki
if(MVIP_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(rapidcheck REQUIRED)
  enable_testing()
  include(GoogleTest)
endif()
if(MVIP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Where the shipped configuration lives (platform YAML, DDS profiles); baked
# into binaries as the default so that a build tree works without installing.
set(MVIP_DEPLOYMENT_DIR "${CMAKE_CURRENT_SOURCE_DIR}/deployment")

# mvip_add_test(NAME name SOURCES a.cpp ... LIBS lib ... LABELS unit ... [TIMEOUT s] [SERIAL] [SECURED])
# One GoogleTest executable; every test case is registered with CTest and
# carries a timeout so that no test process can hang CI. DDS Security is on
# by default in every program; a test binary that does not make its own
# identities (SECURED) runs with the explicit opt-out MVIP_SECURITY=off
# (docs/security.md, "Tests"). mvip-launch turns it back on for the
# processes it starts.
function(mvip_add_test)
  cmake_parse_arguments(T "SERIAL;SECURED" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT MVIP_BUILD_TESTS)
    return()
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 60)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  if(T_SECURED)
    set(T_SECURITY "MVIP_SECURITY=on")
  else()
    set(T_SECURITY "MVIP_SECURITY=off")
  endif()
  gtest_discover_tests(${T_NAME} TEST_LIST ${T_NAME}_cases
    PROPERTIES TIMEOUT ${T_TIMEOUT} RUN_SERIAL ${T_SERIAL} ENVIRONMENT "${T_SECURITY}"
    DISCOVERY_TIMEOUT 30)
  # Not through PROPERTIES: gtest_discover_tests splits a list value there
  # ("integration;security"), which shifts every later key/value pair, so
  # RUN_SERIAL and TIMEOUT silently never reached such tests. A script that
  # CTest includes after the discovered cases sets the labels as one list.
  set(labels_script "${CMAKE_CURRENT_BINARY_DIR}/${T_NAME}_labels.cmake")
  file(WRITE "${labels_script}"
       "if(${T_NAME}_cases)\n  set_tests_properties(\${${T_NAME}_cases} PROPERTIES LABELS \"${T_LABELS}\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels_script}")
endfunction()

# mvip_add_benchmark(NAME name SOURCES a.cpp ... LIBS lib ...)
function(mvip_add_benchmark)
  cmake_parse_arguments(B "" "NAME" "SOURCES;LIBS" ${ARGN})
  if(NOT MVIP_BUILD_BENCHMARKS)
    return()
  endif()
  add_executable(${B_NAME} ${B_SOURCES})
  target_link_libraries(${B_NAME} PRIVATE ${B_LIBS} benchmark::benchmark benchmark::benchmark_main)
endfunction()

# mvip_add_component(NAME name [LIBS lib...] [TEST_LIBS lib...])
# The layout every component folder follows: src/*.cpp except main.cpp form
# mvip_<name>_logic (the DDS-free logic and the Node that wires it to the
# bus), src/main.cpp the executable mvip-<name>, test/*_test.cpp its unit tests.
function(mvip_add_component)
  cmake_parse_arguments(C "" "NAME" "LIBS;TEST_LIBS" ${ARGN})
  set(lib mvip_${C_NAME}_logic)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  list(FILTER sources EXCLUDE REGEX "/main\\.cpp$")
  add_library(${lib} STATIC ${sources})
  target_include_directories(${lib} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${lib} PUBLIC mvip_runtime mvip_core ${C_LIBS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
    add_executable(mvip-${C_NAME} src/main.cpp)
    target_link_libraries(mvip-${C_NAME} PRIVATE ${lib})
  endif()
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
  if(tests)
    mvip_add_test(NAME mvip_${C_NAME}_tests SOURCES ${tests} LIBS ${lib} ${C_TEST_LIBS} LABELS unit TIMEOUT 60)
  endif()
endfunction()

# mvip_default_test_security(): called at the end of a CMakeLists.txt with
# plain add_test() tests (scripts, tools); gives them the same explicit DDS
# Security opt-out as mvip_add_test's unless they set MVIP_SECURITY
# themselves (docs/security.md, "Tests").
function(mvip_default_test_security)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(t IN LISTS tests)
    get_test_property(${t} ENVIRONMENT env)
    if(NOT env MATCHES "MVIP_SECURITY=")
      set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT "MVIP_SECURITY=off")
    endif()
  endforeach()
endfunction()

add_subdirectory(idl)
add_subdirectory(components)
add_subdirectory(ground)
add_subdirectory(deployment/pki)
add_subdirectory(deployment/launcher)
if(MVIP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(MVIP_FUZZ)
  add_subdirectory(tests/fuzz/targets)
endif()
