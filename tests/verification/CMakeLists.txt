# The verification campaign (issue #7): the analysis library, the runner
# mvip-verify with its CI-subset test (label verification), and the in-process
# loop that checks the linear analysis against the loop as flown.
add_subdirectory(analysis)
add_subdirectory(runner)
add_subdirectory(flown_loop)
