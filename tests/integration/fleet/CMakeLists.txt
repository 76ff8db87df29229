# scripts/picket and picket-monitor, end to end
if(NOT TARGET picket-sim OR NOT TARGET picket-robot OR NOT TARGET picket-monitor)
  return()
endif()
picket_add_test(NAME test_fleet_cli SOURCES test_fleet_cli.cpp ../sim/sim_harness.cpp
  LIBS picket_wire picket_test_support nlohmann_json::nlohmann_json LABELS integration SERIAL)
target_include_directories(test_fleet_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../sim)
add_dependencies(test_fleet_cli picket-sim picket-robot picket-monitor)
