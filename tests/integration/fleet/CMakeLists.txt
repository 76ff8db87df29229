# scripts/picket and picket-monitor, end to end
if(NOT TARGET picket-sim OR NOT TARGET picket-robot OR NOT TARGET picket-monitor OR NOT TARGET picket-probe)
  return()
endif()
picket_add_test(NAME test_fleet_cli SOURCES test_fleet_cli.cpp ../sim/sim_harness.cpp
  LIBS picket_wire picket_test_cli nlohmann_json::nlohmann_json LABELS integration SERIAL)
target_include_directories(test_fleet_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../sim)
add_dependencies(test_fleet_cli picket-sim picket-robot picket-monitor picket-probe)
# the command line's cases: every bad value, a fleet that cannot start, a tag in use, sim restart
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME fleet_cli_cases COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_cases.py)
set_tests_properties(fleet_cli_cases PROPERTIES LABELS integration RUN_SERIAL TRUE TIMEOUT 600
  ENVIRONMENT "PICKET_BUILD_DIR=${PROJECT_BINARY_DIR};CYCLONEDDS_URI=file://${PICKET_DDS_CONFIG}")
