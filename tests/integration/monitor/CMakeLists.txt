# picket-monitor on real runs: real sim, real robots (or the responder), real DDS on loopback
if(NOT TARGET picket-sim OR NOT TARGET picket-robot OR NOT TARGET picket-monitor OR NOT TARGET picket-responder)
  return()
endif()
picket_add_test(NAME test_monitor_runs SOURCES test_monitor_runs.cpp ../sim/sim_harness.cpp
  LIBS picket_wire picket_test_support nlohmann_json::nlohmann_json LABELS integration SERIAL)
target_include_directories(test_monitor_runs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../sim)
add_dependencies(test_monitor_runs picket-sim picket-robot picket-monitor picket-responder)
# the monitor at 64 robots (played by the test process): every claim counted, exactly the missed ones reported
picket_add_test(NAME test_monitor_fleet SOURCES test_monitor_fleet.cpp ../sim/sim_harness.cpp
  LIBS picket_wire picket_test_support nlohmann_json::nlohmann_json LABELS integration SERIAL)
target_include_directories(test_monitor_fleet PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../sim)
add_dependencies(test_monitor_fleet picket-sim picket-monitor)
# picket down on a loaded machine: the monitor finishes its report (plots, video) before down returns
if(TARGET picket-probe)
  picket_add_test(NAME test_down_under_load SOURCES test_down_under_load.cpp
    LIBS picket_test_cli nlohmann_json::nlohmann_json LABELS integration SERIAL)
  add_dependencies(test_down_under_load picket-sim picket-robot picket-monitor picket-probe)
endif()
