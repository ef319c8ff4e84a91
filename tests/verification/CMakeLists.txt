# The verification campaign (issue #7): the analysis library and the runner
# mvip-verify with its CI-subset test (label verification).
add_subdirectory(analysis)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/runner/CMakeLists.txt)
  add_subdirectory(runner)
endif()
