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

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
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

# mvip_add_test(NAME name SOURCES a.cpp ... LIBS lib ... LABELS unit ... [TIMEOUT s])
# One GoogleTest executable; every test case is registered with CTest and
# carries a timeout so that no test process can hang CI.
function(mvip_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT MVIP_BUILD_TESTS)
    return()
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 60)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${T_NAME}
    PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
    DISCOVERY_TIMEOUT 30)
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

add_subdirectory(idl)
add_subdirectory(components)
add_subdirectory(ground)
if(MVIP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
