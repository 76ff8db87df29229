picket_add_test(NAME test_sensors
  SOURCES test_sonar.cpp test_camera.cpp
  LIBS picket_sensors)
