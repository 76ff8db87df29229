# real picket-robot processes against a real picket-sim
if(NOT TARGET picket-sim OR NOT TARGET picket-robot)
  return()
endif()
picket_add_test(NAME test_robot_behaviour SOURCES test_robot_behaviour.cpp ../sim/sim_harness.cpp
  LIBS picket_wire picket_test_support LABELS integration SERIAL)
target_include_directories(test_robot_behaviour PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../sim)
add_dependencies(test_robot_behaviour picket-sim picket-robot)
