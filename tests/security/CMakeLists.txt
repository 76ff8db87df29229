# DDS Security: certificates from scripts/picket_secure.py, a real picket-sim and picket-robot processes
# with their secure configs, and attacker participants (picket-secure-probe) with none, a foreign
# authority's, or another robot's identity

# the generator's pure parts (rights table, documents, configs, refusals), without openssl
add_test(NAME picket_secure_script COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_picket_secure.py)
set_tests_properties(picket_secure_script PROPERTIES LABELS "security;unit")

if(NOT TARGET picket-sim OR NOT TARGET picket-robot)
  return()
endif()
add_executable(picket-secure-probe secure_probe.cpp)
target_link_libraries(picket-secure-probe PRIVATE picket_wire CLI11::CLI11)
picket_add_flags(picket-secure-probe)

picket_add_test(NAME test_secure_fleet SOURCES test_secure_fleet.cpp
  LIBS picket_test_support LABELS security SERIAL)
target_compile_definitions(test_secure_fleet PRIVATE PICKET_SECURE_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/picket_secure.py")
add_dependencies(test_secure_fleet picket-sim picket-robot picket-secure-probe)

# the robot's frame-source pin (identity by writer for sensor frames), pure
picket_add_test(NAME test_frame_source SOURCES test_frame_source.cpp LIBS picket_robot_node LABELS security)

# the same without DDS Security: forged RGB-D frames from a second participant, a restarted sim followed
picket_add_test(NAME test_forged_frames SOURCES test_forged_frames.cpp ${PROJECT_SOURCE_DIR}/tests/integration/sim/sim_harness.cpp
  LIBS picket_wire picket_test_support LABELS security SERIAL)
target_include_directories(test_forged_frames PRIVATE ${PROJECT_SOURCE_DIR}/tests/integration/sim)
add_dependencies(test_forged_frames picket-sim picket-robot)

# picket up --secure end to end through the fleet CLI (scripts/picket)
if(TARGET picket-monitor AND TARGET picket-probe)
  picket_add_test(NAME test_secure_cli SOURCES test_secure_cli.cpp
    LIBS picket_test_cli nlohmann_json::nlohmann_json LABELS security SERIAL)
  add_dependencies(test_secure_cli picket-sim picket-robot picket-monitor picket-probe picket-secure-probe)
endif()

# teammates' claims credited by robots only from the participant owning that robot's presence: a second
# participant forges claims for live robot 2, robot 1 itself and robot 7 nobody runs
if(TARGET picket-sim AND TARGET picket-robot)
  picket_add_test(NAME test_forged_claims SOURCES test_forged_claims.cpp ${PROJECT_SOURCE_DIR}/tests/integration/sim/sim_harness.cpp
    LIBS picket_wire picket_test_support LABELS security SERIAL)
  target_include_directories(test_forged_claims PRIVATE ${PROJECT_SOURCE_DIR}/tests/integration/sim)
  add_dependencies(test_forged_claims picket-sim picket-robot)
endif()

# the robots' own refusal counts as the monitor sums them (pure)
picket_add_test(NAME test_robot_refusals SOURCES test_robot_refusals.cpp LIBS picket_metrics picket_report LABELS security)

# a robot's size check of teammates' claims (claims_malformed), pure
picket_add_test(NAME test_claim_malformed SOURCES test_claim_malformed.cpp LIBS picket_robot_node LABELS security)

# the loaders refuse names longer than the wire's bounds (scenario body names, colour class names), pure
picket_add_test(NAME test_name_bounds SOURCES test_name_bounds.cpp LIBS picket_policy picket_scenario picket_idl_types
  LABELS security)

# ClaimGate (services/common): presence intake and the claims filter, over DDS in one process
picket_add_test(NAME test_claim_gate SOURCES test_claim_gate.cpp LIBS picket_common_dds picket_test_support
  LABELS security)

# the IDL bounds against a participant writing an unbounded twin of the fleet's types (DDS only)
idlc_generate(TARGET picket_unbounded_twin FILES unbounded_twin.idl DEFAULT_EXTENSIBILITY final)
picket_add_test(NAME test_idl_bounds SOURCES test_idl_bounds.cpp
  LIBS picket_wire picket_test_support picket_unbounded_twin LABELS security)

# a claims flood (>= 1 kHz for a live robot's id and for a fake id) against robots and the monitor's intake
if(TARGET picket-sim AND TARGET picket-robot)
  picket_add_test(NAME test_claims_flood SOURCES test_claims_flood.cpp
    ${PROJECT_SOURCE_DIR}/tests/integration/sim/sim_harness.cpp
    ${PROJECT_SOURCE_DIR}/services/monitor/claim_intake.cpp ${PROJECT_SOURCE_DIR}/services/monitor/wire_convert.cpp
    LIBS picket_wire picket_test_support picket_common_dds picket_metrics picket_video spdlog::spdlog LABELS security SERIAL)
  target_include_directories(test_claims_flood PRIVATE ${PROJECT_SOURCE_DIR}/tests/integration/sim
    ${PROJECT_SOURCE_DIR}/services/monitor)
  add_dependencies(test_claims_flood picket-sim picket-robot)
endif()
