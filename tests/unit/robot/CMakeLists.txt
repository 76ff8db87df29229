# unit tests of the robot's pure libraries (services/robot/*), one Catch2 executable
picket_add_test(NAME test_robot
  SOURCES
    coordination/assignment_test.cpp
    coordination/claim_cadence_test.cpp
    coordination/far_blob_test.cpp
    coordination/footsteps_test.cpp
    navigation/arithmetic_mean_navigation_test.cpp
    navigation/local_planner_test.cpp
    navigation/mover_watch_test.cpp
    perception/blob_detector_test.cpp
    perception/colour_segmenter_test.cpp
    perception/colour_lighting_test.cpp
    tracking/danger_selector_test.cpp
    tracking/pixel_balance_following_test.cpp
    policy/picket_policy_test.cpp
    policy/thesis_policy_test.cpp
    policy/policy_config_test.cpp
  LIBS picket_policy)

# decision-time micro-benchmark: run by hand (build-*/bin/bench_robot_decision), not by ctest
add_executable(bench_robot_decision bench_robot_decision.cpp)
target_link_libraries(bench_robot_decision PRIVATE picket_policy)
picket_add_flags(bench_robot_decision)
