# The verification campaign (issue #7): the analysis library and the runner
# mvip-verify with its CI-subset test (label verification).
add_subdirectory(analysis)
add_subdirectory(runner)
