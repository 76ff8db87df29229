# the scenario loader: parsing, validation, clutter, and the shipped world files
picket_add_test(NAME test_scenarios
  SOURCES test_parse.cpp test_validation.cpp test_clutter.cpp test_worlds.cpp
  LIBS picket_scenario)
