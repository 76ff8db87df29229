picket_add_test(NAME test_sensors
  SOURCES test_sonar.cpp test_camera.cpp test_sensor_pool.cpp
  LIBS picket_sensors picket_test_world)
