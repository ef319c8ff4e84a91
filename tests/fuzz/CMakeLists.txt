# Fuzzing with libFuzzer (docs/security.md, "Fuzzing"), label `fuzz`. The
# fuzzers need clang (-fsanitize=fuzzer,address,undefined) and this build
# may use gcc, so the fixture test fuzz_build configures the project again
# with clang and MVIP_FUZZ=ON into <build>/fuzz and builds only the fuzzers
# and the libraries they link (targets/CMakeLists.txt). Then one test per
# <name>_fuzz.cpp: replay regressions/<name>/* (inputs that once failed),
# fuzz for MVIP_FUZZ_SECONDS from the seed corpus corpus/<name>, crash
# artifacts in <build>/fuzz/work/<name>/artifacts.
if(MVIP_FUZZ)
  return()  # the clang build itself: it builds the fuzzers (targets/), it does not test them
endif()
set(MVIP_FUZZ_SECONDS 30 CACHE STRING "how long each fuzz test fuzzes (libFuzzer -max_total_time)")
find_program(MVIP_FUZZ_CLANG NAMES clang-14 clang)
find_program(MVIP_FUZZ_CLANGXX NAMES clang++-14 clang++)
set(FUZZ_BUILD ${CMAKE_BINARY_DIR}/fuzz)
set(FUZZ_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh)
# The targets that read serialized samples share one corpus.
foreach(name wire_fastdds wire_cyclone archive_record)
  set(corpus_of_${name} wire)
endforeach()

if(MVIP_FUZZ_CLANG AND MVIP_FUZZ_CLANGXX)
  add_test(NAME fuzz_build COMMAND ${FUZZ_SCRIPT} build ${PROJECT_SOURCE_DIR} ${FUZZ_BUILD}
           ${MVIP_FUZZ_CLANG} ${MVIP_FUZZ_CLANGXX} "${CMAKE_CXX_COMPILER_LAUNCHER}")
  # RUN_SERIAL: a 2-job compile beside timing-sensitive system tests would slow them.
  set_tests_properties(fuzz_build PROPERTIES LABELS fuzz TIMEOUT 3600 RUN_SERIAL TRUE FIXTURES_SETUP mvip_fuzz_build)
else()
  message(STATUS "fuzz: no clang/clang++: the fuzz tests will be skipped (deployment/install-deps.sh installs clang)")
endif()

file(GLOB MVIP_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(source ${MVIP_FUZZ_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" name ${name})
  if(NOT MVIP_FUZZ_CLANG OR NOT MVIP_FUZZ_CLANGXX)
    add_test(NAME fuzz_${name} COMMAND ${CMAKE_COMMAND} -E echo
             "fuzz_${name}: SKIPPED, clang/clang++ not found (deployment/install-deps.sh installs clang and libclang-rt-14-dev)")
    set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz SKIP_REGULAR_EXPRESSION "SKIPPED")
    continue()
  endif()
  if(NOT corpus_of_${name})
    set(corpus_of_${name} ${name})
  endif()
  add_test(NAME fuzz_${name} COMMAND ${FUZZ_SCRIPT} run ${FUZZ_BUILD}/bin/fuzz_${name} ${FUZZ_BUILD}/work/${name}
           ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus_of_${name}} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}
           ${MVIP_FUZZ_SECONDS})
  math(EXPR timeout "${MVIP_FUZZ_SECONDS} + 120")
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT ${timeout} FIXTURES_REQUIRED mvip_fuzz_build)
endforeach()
mvip_default_test_security()
