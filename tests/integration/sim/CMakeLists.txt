# picket-sim as a real process, driven by the test over DDS
if(NOT TARGET picket-sim)
  return()
endif()
picket_add_test(NAME test_sim_fleet SOURCES test_sim_fleet.cpp sim_harness.cpp
  LIBS picket_wire picket_test_support LABELS integration)
target_include_directories(test_sim_fleet PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(test_sim_fleet picket-sim picket-responder picket-teleop)
