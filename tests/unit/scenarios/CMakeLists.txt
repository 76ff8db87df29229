# the scenario loader, the strict config reader's rules, the floor geometry and the shipped worlds
picket_add_test(NAME test_scenarios
  SOURCES parse_test.cpp validation_test.cpp clutter_test.cpp worlds_test.cpp limits_test.cpp footprint_test.cpp
  LIBS picket_scenario)
