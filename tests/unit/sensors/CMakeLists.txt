picket_add_test(NAME test_sensors
  SOURCES sonar_test.cpp camera_test.cpp sensor_pool_test.cpp
  LIBS picket_sensors picket_test_world)
