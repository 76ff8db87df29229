# the ODE world, intruder motion, and the walls the monitor measures
picket_add_test(NAME test_world
  SOURCES world_test.cpp motion_test.cpp walls_test.cpp ode_guard_test.cpp crowd_test.cpp
  LIBS picket_world picket_metrics picket_test_world)
