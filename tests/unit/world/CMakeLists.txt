picket_add_test(NAME test_world
  SOURCES test_world.cpp test_motion.cpp test_geometry2d.cpp
  LIBS picket_world)
